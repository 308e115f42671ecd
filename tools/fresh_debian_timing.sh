#!/usr/bin/env bash
# Times one README set-up command as a new user on a bare Debian 12 would run it: a fresh
# `debootstrap --variant=minbase bookworm` root, a fresh clone of this checkout's HEAD inside it,
# then the command, timed from its start to its end (packages, build, run or tests). This is how the
# README's figures for the two commands were taken (docs/BUILD.md). Needs root, debootstrap and
# network access to deb.debian.org; about 5 minutes for the root before the command starts.
# Usage: sudo bash tools/fresh_debian_timing.sh run|test ROOT_DIR
set -euo pipefail
mode=${1:?usage: fresh_debian_timing.sh run|test ROOT_DIR}
root=${2:?usage: fresh_debian_timing.sh run|test ROOT_DIR}
case "$mode" in
  run) cmd='bash scripts/setup.sh run && ./build/cli/rcac run' ;;
  test) cmd='bash scripts/setup.sh test && ctest --test-dir build --output-on-failure -j 2 -LE "long|toolchain"' ;;
  *) echo "usage: fresh_debian_timing.sh run|test ROOT_DIR" >&2; exit 2 ;;
esac
[ ! -e "$root" ] || { echo "$root exists: give a new directory" >&2; exit 2; }
src=$(cd "$(dirname "$0")/.." && pwd)
debootstrap --variant=minbase bookworm "$root" http://deb.debian.org/debian >"$root.debootstrap.log" 2>&1
cleanup() { umount -R "$root/dev" "$root/sys" 2>/dev/null || true; umount "$root/proc" 2>/dev/null || true; }
trap cleanup EXIT
mount -t proc proc "$root/proc"
mount --rbind /dev "$root/dev"
mount --rbind /sys "$root/sys"
cp /etc/resolv.conf "$root/etc/resolv.conf"
git clone -q "$src" "$root/root/rcac"  # the chroot has no git: cloned from outside, as a user's clone
chroot "$root" /usr/bin/env -i PATH=/usr/sbin:/usr/bin:/sbin:/bin HOME=/root bash -c \
  "cd /root/rcac && start=\$(date +%s) && { $cmd; } ; status=\$?; echo \"fresh_debian_timing: $mode: \$(( \$(date +%s) - start )) s, exit \$status\"; exit \$status"
