#!/bin/sh
# Runs a CAN test program against REAL SocketCAN (kernel vcan) inside a QEMU VM, for hosts whose
# kernel has no CAN support.
#
# usage: run_vcan_test.sh WORK_DIR TEST_BINARY [TEST_ARGS...]
#   WORK_DIR     scratch dir in the build tree (kernel, initramfs and logs are written there)
#   TEST_BINARY  program run inside the VM after vcan0 is up; its stdout/stderr appear on the
#                serial console.
# Environment:
#   RPC_VCAN_EXTRA_BINS  space-separated programs copied to /bin and run without arguments after
#                        the test; each must exit 0 too (e.g. a GoogleTest binary).
#   RPC_VCAN_EXTRA_CMDS  shell command line run last, output reported only (not checked).
#   RPC_VCAN_TIMEOUT     seconds before the VM is killed (600).
# Exit: 0 if the in-VM test (and every extra binary) exited 0, 1 if not or the VM did not report,
#       77 (ctest SKIP_RETURN_CODE) if qemu-system-x86_64, busybox-static or a kernel with CAN
#       modules is not installed (apt-get install qemu-system-x86 busybox-static linux-image-amd64).
#
# Recipe: the Debian kernel (/boot/vmlinuz-V) is unpacked to its ELF vmlinux (faster boot; PVH
# entry) when possible; an initramfs holds static busybox, the modules can, can-raw, can-dev, vcan
# (plus their modules.dep dependencies), the test binary and its shared libraries (by ldd). /init
# loads the modules, creates vcan0, runs the test, prints "VCAN_TEST_EXIT=<rc>" and powers off.
# QEMU runs with TCG (-accel tcg): the host's KVM device is paravirtual and stock kernels hang.
set -eu

SKIP=77
work=${1:?work dir}
bin=${2:?test binary}
shift 2

qemu=$(command -v qemu-system-x86_64 || true)
busybox=""
for b in /bin/busybox /usr/bin/busybox; do
  # busybox-static: ldd reports "not a dynamic executable"
  if [ -x "$b" ] && ! ldd "$b" >/dev/null 2>&1; then busybox=$b; break; fi
done
kver=""
for k in $(ls -1 /boot/vmlinuz-* 2>/dev/null | sort -V -r); do
  v=${k#/boot/vmlinuz-}
  if [ -n "$(find /lib/modules/$v/kernel/net/can -name 'can.ko*' 2>/dev/null)" ]; then kver=$v; break; fi
done
if [ -z "$qemu" ] || [ -z "$busybox" ] || [ -z "$kver" ]; then
  echo "SKIP: need qemu-system-x86_64 ($qemu), static busybox ($busybox), kernel with CAN modules ($kver)"
  exit $SKIP
fi
[ -x "$bin" ] || { echo "FAIL: test binary $bin not found"; exit 1; }

mkdir -p "$work"
work=$(cd "$work" && pwd)
moddir=/lib/modules/$kver

# --- kernel: prefer the uncompressed ELF vmlinux (PVH boot), cached per kernel version --------
kernel=/boot/vmlinuz-$kver
vmlinux=$work/vmlinux-$kver
if [ ! -s "$vmlinux" ]; then
  "$(dirname "$0")/extract_vmlinux.sh" "$kernel" > "$vmlinux.tmp" 2>/dev/null && mv "$vmlinux.tmp" "$vmlinux" || rm -f "$vmlinux.tmp"
fi
if [ -s "$vmlinux" ] && grep -q "CONFIG_PVH=y" "/boot/config-$kver" 2>/dev/null; then kernel=$vmlinux; fi

# --- initramfs ---------------------------------------------------------------------------------
root=$work/initramfs
rm -rf "$root"
mkdir -p "$root/bin" "$root/sbin" "$root/lib/modules" "$root/proc" "$root/sys" "$root/dev" "$root/tmp"
cp "$busybox" "$root/bin/busybox"
for a in sh mount insmod ip poweroff echo cat sleep; do ln -s busybox "$root/bin/$a"; done

# Modules in dependency order (modules.dep lists dependencies of each module).
modlist=""
add_module() {  # $1 = path relative to $moddir as in modules.dep
  case " $modlist " in *" $1 "*) return ;; esac
  deps=$(grep "^$1:" "$moddir/modules.dep" | cut -d: -f2)
  for d in $deps; do add_module "$d"; done
  modlist="$modlist $1"
}
for m in can can-raw can-dev vcan; do
  rel=$(cut -d: -f1 "$moddir/modules.dep" | grep -E "/$m\.ko(\.xz|\.zst|\.gz)?$" | head -n1)
  [ -n "$rel" ] || { echo "FAIL: module $m not in $moddir/modules.dep"; exit 1; }
  add_module "$rel"
done
loads=""
for rel in $modlist; do
  name=$(basename "$rel")
  case "$name" in
    *.xz) xz -dc "$moddir/$rel" > "$root/lib/modules/${name%.xz}"; name=${name%.xz} ;;
    *.zst) zstd -qdc "$moddir/$rel" > "$root/lib/modules/${name%.zst}"; name=${name%.zst} ;;
    *.gz) gzip -dc "$moddir/$rel" > "$root/lib/modules/${name%.gz}"; name=${name%.gz} ;;
    *) cp "$moddir/$rel" "$root/lib/modules/$name" ;;
  esac
  loads="$loads /lib/modules/$name"
done

# Test binary and its shared libraries (and the dynamic loader) at their host paths.
cp "$bin" "$root/bin/vcan_test"
extra_runs=""
for x in ${RPC_VCAN_EXTRA_BINS:-}; do
  [ -x "$x" ] || { echo "FAIL: extra binary $x not found"; exit 1; }
  cp "$x" "$root/bin/"
  extra_runs="$extra_runs /bin/$(basename "$x")"
done
for b in "$bin" ${RPC_VCAN_EXTRA_BINS:-}; do
  for lib in $(ldd "$b" | grep -oE '/[^ ]+' | sort -u); do
    mkdir -p "$root$(dirname "$lib")"
    cp -L "$lib" "$root$lib"
  done
done

cat > "$root/init" <<INIT
#!/bin/sh
mount -t proc proc /proc
mount -t sysfs sysfs /sys
mount -t devtmpfs devtmpfs /dev 2>/dev/null
for m in $loads; do insmod \$m || echo "insmod \$m failed"; done
ip link set up lo
ip link add dev vcan0 type vcan && ip link set up vcan0 || echo "vcan0 setup failed"
echo; echo "VCAN_TEST_BEGIN kernel=\$(cat /proc/sys/kernel/osrelease)"
/bin/vcan_test $*
echo "VCAN_TEST_EXIT=\$?"
for x in $extra_runs; do \$x; echo "VCAN_CHECK_EXIT \$x=\$?"; done
${RPC_VCAN_EXTRA_CMDS:-}
poweroff -f
INIT
chmod +x "$root/init"

initrd=$work/initramfs.cpio.gz
if command -v cpio >/dev/null; then
  (cd "$root" && find . | cpio -o -H newc --quiet | gzip -1 > "$initrd")
else
  (cd "$root" && find . | "$busybox" cpio -o -H newc | gzip -1 > "$initrd")
fi

# --- boot ----------------------------------------------------------------------------------------
log=$work/console.log
start=$(date +%s.%N)
timeout "${RPC_VCAN_TIMEOUT:-600}" "$qemu" -accel tcg -m 512 -nographic -no-reboot -nodefaults \
  -serial stdio -kernel "$kernel" -initrd "$initrd" \
  -append "console=ttyS0 quiet panic=-1" < /dev/null > "$log" 2>&1 || true
end=$(date +%s.%N)
# Console without the firmware's escape sequences and kernel log lines.
tr -d '\r' < "$log" | sed 's/\x1b\[[0-9;?]*[a-zA-Z]//g; s/\x1bc//g' | grep -vE '^\s*$|^\[ *[0-9]|SeaBIOS|Booting from' || true
echo "qemu wall time: $(awk "BEGIN{printf \"%.2f\", $end - $start}") s (kernel $(basename "$kernel"))"
rc=$(tr -d '\r' < "$log" | sed -n 's/^VCAN_TEST_EXIT=\([0-9]*\).*/\1/p' | head -n1)
[ "$rc" = "0" ] || { echo "FAIL: in-VM test exit code '${rc:-none}'"; exit 1; }
for x in $extra_runs; do
  xrc=$(tr -d '\r' < "$log" | sed -n "s|^VCAN_CHECK_EXIT $x=\\([0-9]*\\).*|\\1|p" | head -n1)
  [ "$xrc" = "0" ] || { echo "FAIL: in-VM $x exit code '${xrc:-none}'"; exit 1; }
done
echo "PASS: in-VM tests passed"
exit 0
