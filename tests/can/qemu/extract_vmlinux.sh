#!/bin/sh
# Writes the uncompressed ELF vmlinux contained in a bzImage to stdout (same idea as the kernel's
# scripts/extract-vmlinux: find the compressed payload by its magic and decompress it).
# usage: extract_vmlinux.sh BZIMAGE > vmlinux      exit 1 if no payload could be unpacked
set -u
img=${1:?bzImage}
try() {  # $1 = magic (grep -P bytes), $2 = decompressor command
  for off in $(LC_ALL=C grep -obUaP "$1" "$img" 2>/dev/null | cut -d: -f1); do
    tail -c +$((off + 1)) "$img" | $2 > "$tmp" 2>/dev/null
    if [ "$(head -c 4 "$tmp" | od -An -c | tr -d ' \n')" = "177ELF" ]; then cat "$tmp"; rm -f "$tmp"; exit 0; fi
  done
}
tmp=$(mktemp)
try '\xFD\x37\x7A\x58\x5A\x00' 'xz -dc --single-stream'
try '\x28\xB5\x2F\xFD' 'zstd -qdc'
try '\x1F\x8B\x08' 'gzip -dc'
rm -f "$tmp"
exit 1
