#!/usr/bin/env bash
# The Debian packages installed for real: `apt-get install ./*.deb` into a minimal Debian 12
# chroot made with debootstrap (apt resolves the Debian libraries the packages depend on from the
# mirror, so their Depends must be right and complete; the maintainer scripts run), then the
# installed brick is used as the service would use it: the `sfc` user, /etc/sfc/brick.yaml, the
# units; validate and verify every shipped manifest and run the demo and NCB bricks as `sfc`; then
# remove and purge, and nothing of the packages may be left behind.
#   usage: test_chroot_install.sh [--base-only] BUILD_DIR DEBS_DIR SCRATCH_DIR     (exit 77: skipped)
# --base-only makes (or finds) the cached base and stops: a ctest fixture runs it while the
# packages are being packed, so debootstrap does not wait for cpack.
# DEBS_DIR: the .deb files of this build (tests/packaging/test_packages.sh packs them); when they
# are missing or older than the build's sfc-brick, the packages are packed here.
# SFC_DEBIAN_MIRROR overrides the mirror (default: the first bookworm URI of this machine's apt
# sources). The debootstrapped base is cached as SCRATCH_DIR/../chroot-base.tar, and apt's
# downloads in SCRATCH_DIR/../chroot-apt-archives: a re-run skips debootstrap and the downloads.
set -euo pipefail
base_only=0
if [ "${1:-}" = --base-only ]; then base_only=1; shift; fi
build=$(cd "$1" && pwd)
debs=$2
scratch=$3
suite=bookworm
fail() { echo "FAIL: $*" >&2; exit 1; }
skip() { echo "SKIP: $*"; exit 77; }
step() { echo "== $* ($(( $(date +%s) - t0 )) s)"; }
t0=$(date +%s)

[ "$(id -u)" -eq 0 ] || skip "needs root (debootstrap, chroot, mount); run ctest as root to include it"

# The mirror this machine's apt uses for a suite (bookworm, bookworm-security).
mirror_for() {
  local f s=$1
  for f in /etc/apt/sources.list.d/*.sources; do
    [ -e "$f" ] || continue
    # deb822 stanzas: the first URI of the first one whose Suites name the suite.
    awk -v s="$s" 'BEGIN { RS = ""; FS = "\n" }
      { uris = ""; ok = 0
        for (i = 1; i <= NF; i++) {
          if ($i ~ /^URIs:/) { uris = $i; sub(/^URIs:[ \t]*/, "", uris) }
          if ($i ~ /^Suites:/ && (" " $i " ") ~ (" " s " ")) ok = 1
        }
        if (ok && uris != "") { split(uris, u, /[ \t]+/); print u[1]; exit } }' "$f"
  done
  cat /etc/apt/sources.list /etc/apt/sources.list.d/*.list 2>/dev/null |
    awk -v s="$s" '$1 == "deb" { for (i = 2; i <= NF; i++) if ($i ~ /^[a-z]+:\/\//) { if ($(i+1) == s) print $i; break } }' || true
}
mirror=${SFC_DEBIAN_MIRROR:-$(mirror_for "$suite" | head -1 || true)}
[ -n "$mirror" ] || skip "no Debian $suite mirror in /etc/apt/sources.list*; set SFC_DEBIAN_MIRROR"
mirror=${mirror%/}
fetch_ok() {
  if command -v wget >/dev/null; then wget -q -T 10 -t 1 --spider "$1"
  elif command -v curl >/dev/null; then curl -fsI -m 10 "$1" >/dev/null
  else return 1; fi
}
fetch_ok "$mirror/dists/$suite/Release" || skip "the mirror $mirror is unreachable (no $mirror/dists/$suite/Release)"

mkdir -p "$scratch"
scratch=$(cd "$scratch" && pwd)
cache=$(dirname "$scratch")
base_tar=$cache/chroot-base.tar
archives=$cache/chroot-apt-archives
base_key="2 $suite minbase $mirror $(dpkg --print-architecture)"  # 2: the base's format
if [ ! -e "$base_tar" ] || [ "$(cat "$base_tar.key" 2>/dev/null)" != "$base_key" ]; then
  command -v debootstrap >/dev/null || skip "debootstrap is not installed (Debian package debootstrap)"
fi

# Containers may forbid what debootstrap and the test do: find out before, and skip.
probe=$scratch/mount-probe
mkdir -p "$probe"
if mount -t proc proc "$probe" 2>"$scratch/mount.log"; then umount "$probe"; else
  skip "cannot mount /proc ($(cat "$scratch/mount.log")): needs CAP_SYS_ADMIN (a privileged container or a machine)"
fi
rmdir "$probe"
chroot / true 2>/dev/null || skip "cannot chroot: needs CAP_SYS_CHROOT"

root=$scratch/root
mounted=()
# Never delete through a mount: a bind of /dev or /sys left over from an interrupted run.
unmount_all() {
  local i
  for (( i = ${#mounted[@]} - 1; i >= 0; i-- )); do
    umount "${mounted[i]}" 2>/dev/null || umount -l "${mounted[i]}" 2>/dev/null || true
  done
  mounted=()
  local m
  for m in $(awk -v r="$root/" 'index($2, r) == 1 { print $2 }' /proc/mounts | sort -r); do
    umount "$m" 2>/dev/null || umount -l "$m" 2>/dev/null || true
  done
}
trap unmount_all EXIT
clean_root() {
  unmount_all
  if awk -v r="$root/" 'index($2, r) == 1 { found = 1 } END { exit !found }' /proc/mounts; then
    fail "$root still has mounts (see /proc/mounts); not deleting it"
  fi
  rm -rf --one-file-system "$root"
}
clean_root
mkdir -p "$scratch" "$archives/partial"

make_base() {  # the cached base, debootstrapped first when there is none for this mirror
  if [ -e "$base_tar" ] && [ "$(cat "$base_tar.key" 2>/dev/null)" = "$base_key" ]; then
    echo "from the cached $base_tar"
  else
    rm -f "$base_tar" "$base_tar.key"
    echo "debootstrap --variant=minbase $suite from $mirror"
    debootstrap --variant=minbase --cache-dir="$archives" "$suite" "$root" "$mirror" >"$scratch/debootstrap.log" 2>&1 ||
      { tail -30 "$scratch/debootstrap.log"; fail "debootstrap failed (log: $scratch/debootstrap.log)"; }
    # The point releases and security updates, as a Debian 12 machine has them.
    local updates sec
    updates=$(mirror_for "$suite-updates" | head -1 || true)
    printf 'deb %s %s main\n' "$mirror" "$suite" "${updates:-$mirror}" "$suite-updates" >"$root/etc/apt/sources.list"
    sec=$(mirror_for "$suite-security" | head -1 || true)
    [ -z "$sec" ] || echo "deb ${sec%/} $suite-security main" >>"$root/etc/apt/sources.list"
    # apt-get update exits 0 when a source fails; a base without it would install stale packages.
    if ! chroot "$root" apt-get update -qq >"$scratch/apt-update.log" 2>&1 ||
       grep -qE '^(W|E): (Failed to fetch|Some index files failed)' "$scratch/apt-update.log"; then
      cat "$scratch/apt-update.log" "$root/etc/apt/sources.list"; fail "apt-get update in the chroot"
    fi
    rm -f "$root"/var/cache/apt/archives/*.deb
    tar -C "$root" -cf "$base_tar.tmp" . && mv "$base_tar.tmp" "$base_tar"
    echo "$base_key" >"$base_tar.key"
    clean_root
  fi
}
step "a minimal Debian 12 root"
make_base
[ $base_only -eq 0 ] || { echo "PASS: the base is $base_tar"; exit 0; }

step "the packages"
version=$(sed -n 's/^set(CPACK_PACKAGE_VERSION "\(.*\)")$/\1/p' "$build/CPackConfig.cmake")
[ -n "$version" ] || fail "no CPACK_PACKAGE_VERSION in $build/CPackConfig.cmake"
packages=(sfc-brick sfc-brick-dev sfc-brick-ranger3d sfc-brick-ncb sfc-brick-dds)
fresh=1
for p in "${packages[@]}"; do
  f=$(ls "$debs"/"${p}_${version}"_*.deb 2>/dev/null | head -1 || true)
  [ -n "$f" ] && [ "$f" -nt "$build/bin/sfc-brick" ] || fresh=0
done
if [ $fresh -eq 0 ]; then
  echo "no current packages in $debs: cpack -G DEB"
  debs=$scratch/out
  cpack -G DEB --config "$build/CPackConfig.cmake" -B "$debs" >"$scratch/cpack.log" 2>&1 ||
    { cat "$scratch/cpack.log"; fail "cpack failed"; }
fi
debs=$(cd "$debs" && pwd)

mkdir -p "$root"
tar -C "$root" -xf "$base_tar"

# /proc for the host (it finds its plugins from /proc/self/exe), /sys and /dev for libusb.
mount_in() {  # mount ARGS... TARGET
  mount "$@" 2>"$scratch/mount.log" || skip "cannot mount in the chroot ($(cat "$scratch/mount.log")): needs CAP_SYS_ADMIN"
  mounted+=("${!#}")
}
mount_in -t proc proc "$root/proc"
mount_in --bind /sys "$root/sys"
mount_in --bind /dev "$root/dev"
mount_in --bind "$archives" "$root/var/cache/apt/archives"
in_root() { chroot "$root" env -i PATH=/usr/sbin:/usr/bin:/sbin:/bin LC_ALL=C.UTF-8 DEBIAN_FRONTEND=noninteractive "$@"; }

# What the root holds before: after the purge, the same must be left (bar apt's and dpkg's own
# records, logs, /run (a tmpfs on a running system) and the system user, which Debian keeps).
snapshot() { (cd "$root" && find . -xdev \( -path ./proc -o -path ./sys -o -path ./dev -o -path ./tmp -o -path ./run \
  -o -path ./var/cache -o -path ./var/log -o -path ./var/lib/apt -o -path ./var/lib/dpkg \) -prune -o -print | sort); }
snapshot >"$scratch/before.txt"

step "apt-get install ./sfc-brick*.deb"
mkdir -p "$root/tmp/debs"
for p in "${packages[@]}"; do cp "$debs/${p}_${version}"_*.deb "$root/tmp/debs/"; done
install_log=$scratch/apt-install.log
: >"$install_log"
# No fsync in a throw-away root: it halves the install time on a loaded machine.
unsafe=-oDpkg::Options::=--force-unsafe-io
apt_install() { in_root apt-get install -y -q --no-install-recommends $unsafe "${@/#//tmp/debs/}" >>"$install_log" 2>&1; }
debfiles=$(cd "$root/tmp/debs" && ls *.deb)
# shellcheck disable=SC2086
if ! apt_install $debfiles; then
  # The cached package lists may have gone stale against the mirror: refresh once.
  if grep -qE '^(E: Failed to fetch|E: Unable to fetch|Err:)' "$install_log"; then
    in_root apt-get update -qq >>"$install_log" 2>&1 || { cat "$install_log"; fail "apt-get update in the chroot"; }
    # shellcheck disable=SC2086
    apt_install $debfiles || { cat "$install_log"; fail "apt-get install of the packages failed"; }
  else
    cat "$install_log"; fail "apt-get install of the packages failed (their Depends, or a maintainer script)"
  fi
fi
echo "installed, with $(grep -c '^Setting up ' "$install_log") packages set up (log: $install_log)"
for p in "${packages[@]}"; do
  [ "$(in_root dpkg-query -W -f='${Status} ${Version}' "$p")" = "install ok installed $version" ] ||
    fail "$p is not installed: $(in_root dpkg-query -W -f='${Status} ${Version}' "$p" 2>&1)"
done
out=$(in_root dpkg --verify "${packages[@]}" 2>&1) || true
[ -z "$out" ] || fail "dpkg --verify: installed files differ from the packages: $out"

step "what the maintainer scripts and the packages set up"
in_root getent passwd sfc >/dev/null || fail "postinst made no user sfc"
in_root getent group sfc >/dev/null || fail "postinst made no group sfc (the udev rule gives it the USB sensors)"
pw=$(in_root getent passwd sfc)
IFS=: read -r _ _ uid gid _ home shell <<<"$pw"
[ "$uid" -lt 1000 ] || fail "sfc is not a system user: $pw"
[ "$home" = /var/lib/sfc ] || fail "sfc's home is $home, not the units' state directory /var/lib/sfc: $pw"
[ "$shell" = /usr/sbin/nologin ] || fail "sfc can log in: $pw"
[ "$(in_root id -gn sfc)" = sfc ] || fail "sfc's primary group is $(in_root id -gn sfc), the units say Group=sfc"
echo "user: $pw"
cmp -s "$root/etc/sfc/brick.yaml" "$root/usr/share/sfc/configs/demo.yaml" ||
  fail "postinst did not make /etc/sfc/brick.yaml from demo.yaml"
[ "$(stat -c '%U:%G %a' "$root/etc/sfc/brick.yaml")" = "root:root 644" ] ||
  fail "/etc/sfc/brick.yaml is $(stat -c '%U:%G %a' "$root/etc/sfc/brick.yaml"), want root:root 644 (sfc reads it)"
# The postinst again (an upgrade or reinstall runs it too): the user exists, and an edited
# brick.yaml stays as the administrator left it.
echo "# edited here" >>"$root/etc/sfc/brick.yaml"
in_root dpkg-reconfigure sfc-brick >"$scratch/reconfigure.log" 2>&1 || { cat "$scratch/reconfigure.log"; fail "postinst configure run twice"; }
tail -1 "$root/etc/sfc/brick.yaml" | grep -qx "# edited here" || fail "the postinst overwrote an edited /etc/sfc/brick.yaml"
for f in /usr/lib/systemd/system/sfc-brick.service /usr/lib/systemd/system/sfc-brick@.service \
         /usr/lib/sysusers.d/sfc-brick.conf /usr/lib/udev/rules.d/60-sfc-brick.rules; do
  [ -f "$root$f" ] || fail "$f is not installed"
done
# Every packaged file and directory: root's, not writable by group or others (an sfc process must
# not be able to swap a plugin), plugins and programs executable by all.
bad=$(in_root sh -c 'dpkg -L '"${packages[*]}"' | sort -u | while read -r f; do
        if [ -e "$f" ] && [ ! -L "$f" ]; then stat -c "%U:%G %a %n" "$f"; fi; done' |
      awk '$1 != "root:root" || substr($2, length($2) - 1, 1) ~ /[2367]/ || substr($2, length($2), 1) ~ /[2367]/')
[ -z "$bad" ] || fail "packaged files not root's or writable by others:
$bad"
for f in /usr/bin/sfc-brick /usr/bin/sfc /usr/bin/sfc-listen; do
  [ "$(stat -c %a "$root$f")" = 755 ] || fail "$f has mode $(stat -c %a "$root$f"), want 755"
done

step "the installed brick, as the service user"
# What systemd would do for the units (there is none running in the chroot): User=, UMask=, the
# StateDirectory= list as $STATE_DIRECTORY, in its order, WorkingDirectory=.
state_dirs() {  # UNIT INSTANCE: $STATE_DIRECTORY for it
  sed -n 's/^StateDirectory=//p' "$root/usr/lib/systemd/system/$1" | sed "s/%i/$2/g" |
    tr ' ' '\n' | sed 's|^|/var/lib/|' | paste -sd:
}
as_sfc() {  # STATE_DIRECTORY COMMAND...: as sfc, in the first state directory, as the units run it
  local dirs=$1 d; shift
  for d in ${dirs//:/ }; do install -d -o "$uid" -g "$gid" -m 0750 "$root$d"; done
  chroot --userspec="$uid:$gid" --groups="$gid" "$root" env -i PATH=/usr/bin:/bin LC_ALL=C.UTF-8 \
    HOME=/var/lib/sfc STATE_DIRECTORY="$dirs" CYCLONEDDS_URI=file:///usr/share/sfc/configs/dds/loopback.xml \
    sh -c 'cd "${STATE_DIRECTORY%%:*}" && umask 0027 && exec "$@"' sh "$@"
}
service_state=$(state_dirs sfc-brick.service "")
ncb_state=$(state_dirs sfc-brick@.service ncb)
echo "STATE_DIRECTORY: sfc-brick.service $service_state, sfc-brick@ncb $ncb_state"
[ -f "$root/usr/share/sfc/configs/dds/loopback.xml" ] || fail "sfc-brick-dds ships no configs/dds/loopback.xml"
manifests=$(cd "$root" && ls usr/share/sfc/configs/*.yaml | sed 's|^|/|')
n=0
for m in $manifests /etc/sfc/brick.yaml; do
  as_sfc "$service_state" sfc-brick validate "$m" >"$scratch/validate.log" 2>&1 ||
    { cat "$scratch/validate.log"; fail "sfc-brick validate $m"; }
  as_sfc "$service_state" sfc-brick plugins --verify "$m" >"$scratch/verify.log" 2>&1 ||
    { cat "$scratch/verify.log"; fail "sfc-brick plugins --verify $m"; }
  grep -q "^ok   .*, /usr/lib/sfc/plugins/" "$scratch/verify.log" || { cat "$scratch/verify.log"; fail "$m: plugins not from /usr/lib/sfc/plugins"; }
  n=$((n + 1))
done
echo "validate and plugins --verify: $n manifests ok"
run_brick() {  # STATE_DIRECTORY MANIFEST: 2 s, exit 0, the host's start and drain
  local log
  log=$scratch/run-$(basename "$2" .yaml).log
  local rc=0
  as_sfc "$1" sfc-brick run "$2" --for 2 >"$log" 2>&1 || rc=$?
  [ $rc -eq 0 ] || { cat "$log"; fail "sfc-brick run $2 --for 2 as sfc exited $rc"; }
  grep -q "brick running" "$log" && grep -q "module summary" "$log" || { cat "$log"; fail "no run in $log"; }
  echo "ran $2 as sfc for 2 s: $(grep -c 'module summary' "$log") module summaries"
}
run_brick "$service_state" /etc/sfc/brick.yaml
# The NCB brick with no Geiger counter plugged in: gmc-geiger waits for it (as test_packages.sh
# runs it); dds-publisher opens its spool in the state directory.
run_brick "$ncb_state" /usr/share/sfc/configs/ncb.yaml
# Its own state directory, not the one all instances share.
[ -d "$root/var/lib/sfc/ncb/spool" ] || fail "sfc-brick@ncb made no spool in its own /var/lib/sfc/ncb (STATE_DIRECTORY=$ncb_state): $(cd "$root/var/lib/sfc" && find . -maxdepth 2)"
[ "$(stat -c %u "$root/var/lib/sfc/ncb/spool")" = "$uid" ] || fail "the spool is not sfc's: $(ls -lnd "$root/var/lib/sfc/ncb/spool")"

step "apt-get remove, then purge"
rm -rf "$root/tmp/debs"
in_root apt-get remove -y -q $unsafe "${packages[@]}" >"$scratch/apt-remove.log" 2>&1 || { cat "$scratch/apt-remove.log"; fail "apt-get remove"; }
[ -e "$root/usr/bin/sfc-brick" ] && fail "apt-get remove left /usr/bin/sfc-brick"
[ -e "$root/etc/sfc/brick.yaml" ] || fail "apt-get remove (not purge) deleted the configuration /etc/sfc/brick.yaml"
# Removed packages with a postrm or conffiles stay known to dpkg ("rc") until purged.
removed=$(in_root dpkg-query -W -f='${Package} ${db:Status-Abbrev}\n' "${packages[@]}" 2>/dev/null | awk '$2 == "rc" { print $1 }' || true)
echo "after remove, config-files left of: ${removed:-nothing}"
[[ " $removed " == *" sfc-brick "* ]] || fail "sfc-brick is not in state config-files after remove (its postrm purges /etc/sfc)"
# shellcheck disable=SC2086
in_root apt-get purge -y -q $unsafe $removed >"$scratch/apt-purge.log" 2>&1 || { cat "$scratch/apt-purge.log"; fail "apt-get purge"; }
[ ! -e "$root/etc/sfc" ] || fail "the purge left /etc/sfc: $(ls -la "$root/etc/sfc")"
[ ! -e "$root/var/lib/sfc" ] || fail "the purge left the state directory /var/lib/sfc"
in_root apt-get autoremove --purge -y -q $unsafe >>"$scratch/apt-purge.log" 2>&1 || { cat "$scratch/apt-purge.log"; fail "apt-get autoremove --purge"; }
left=$(in_root dpkg-query -W -f='${Package} ${db:Status-Abbrev}\n' 'sfc-brick*' 2>/dev/null | awk '$2 != "un"' || true)
[ -z "$left" ] || fail "dpkg still knows: $left"
snapshot >"$scratch/after.txt"
# Debian keeps system users on purge (their files may outlive the package): /etc/passwd and
# friends change, nothing else may.
diff=$(diff "$scratch/before.txt" "$scratch/after.txt" | grep '^[<>]' |
       grep -vE '^[<>] \./etc/(passwd|group|shadow|gshadow|subuid|subgid)-?$' || true)
[ -z "$diff" ] || fail "the purge left the root different from before the install (< gone, > left behind):
$diff"
in_root getent passwd sfc >/dev/null && echo "purged: nothing left but the system user sfc (kept, as Debian does)"
# The root stays for a look (the next run deletes it): deleting it here would cost CI half a minute.
echo "PASS ($(( $(date +%s) - t0 )) s)"
