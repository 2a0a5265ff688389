#!/usr/bin/env bash
# Idempotent set-up: installs the Debian packages in scripts/packages.txt that
# are missing (as root with apt-get; otherwise prints the exact command and
# stops), configures the build in ./build (Release, -O3) and builds it.
# A second run changes nothing and takes seconds.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${RPC_BUILD_DIR:-$root/build}"
jobs="${RPC_JOBS:-$(nproc)}"

mapfile -t wanted < <(grep -vE '^\s*(#|$)' "$root/scripts/packages.txt")
missing=()
for p in "${wanted[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -eq 0 ]; then
    echo "bootstrap: installing ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    if ! apt-get install -y --no-install-recommends "${missing[@]}"; then
      apt-get update
      apt-get install -y --no-install-recommends "${missing[@]}"
    fi
  else
    echo "bootstrap: missing Debian packages. Run as root:"
    echo "  sudo apt-get update && sudo apt-get install -y --no-install-recommends ${missing[*]}"
    exit 1
  fi
fi

if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release
fi
cmake --build "$build" -j "$jobs"

# The browser-side packages (web/: @mcap/core for the MCAP read-back test), pinned by the
# committed lockfile; reinstalled when the lockfile changes.
if [ -f "$root/web/package-lock.json" ]; then
  if ! command -v npm > /dev/null; then
    echo "bootstrap: npm (Node 20) is needed for web/ (apt-get install nodejs npm)"; exit 1
  fi
  if [ ! -f "$root/web/node_modules/.package-lock.json" ] || [ "$root/web/package-lock.json" -nt "$root/web/node_modules/.package-lock.json" ]; then
    npm ci --prefix "$root/web" --no-audit --no-fund
  fi
fi

# The key of authenticated commands (hardware launches sign and verify with it; lib/auth).
key="${RPC_AUTH_KEY:-$HOME/.config/rpc/auth.key}"
if [ ! -e "$key" ]; then
  mkdir -p "$(dirname "$key")"
  (umask 077 && head -c 32 /dev/urandom > "$key")
  echo "bootstrap: made the command-authentication key $key (mode 0600)"
fi
