# Cross-compiling for 64-bit ARM Debian 12 (a brick computer) with Debian's cross compiler
# (g++-aarch64-linux-gnu) against a sysroot of Debian's arm64 packages:
#   tools/dev arm64      # fills the sysroot, configures preset arm64, builds, runs the tests
# The sysroot (default: build-arm64/sysroot, or -DSFC_ARM64_SYSROOT=DIR) holds the arm64 -dev
# packages unpacked with dpkg -x, so nothing is installed on the build machine for the target
# and packages that cannot be co-installed as multiarch (libyaml-cpp-dev, libumockdev-dev) work.
# Tests run under qemu-user (CMAKE_CROSSCOMPILING_EMULATOR). docs/deployment.md, section arm64.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(_sfc_triplet aarch64-linux-gnu)
set(CMAKE_C_COMPILER ${_sfc_triplet}-gcc)
set(CMAKE_CXX_COMPILER ${_sfc_triplet}-g++)
set(CMAKE_LIBRARY_ARCHITECTURE ${_sfc_triplet})

if(NOT SFC_ARM64_SYSROOT)
  get_filename_component(SFC_ARM64_SYSROOT ${CMAKE_CURRENT_LIST_DIR}/../../build-arm64/sysroot ABSOLUTE)
endif()
if(NOT EXISTS ${SFC_ARM64_SYSROOT}/usr/include)
  message(FATAL_ERROR "No arm64 sysroot at ${SFC_ARM64_SYSROOT}: run `tools/dev arm64` (it unpacks Debian's "
                      "arm64 packages there), or pass -DSFC_ARM64_SYSROOT=DIR")
endif()
# try_compile projects read this file again in their own directories: hand the path on.
list(APPEND CMAKE_TRY_COMPILE_PLATFORM_VARIABLES SFC_ARM64_SYSROOT)

# Debian's cross gcc is multiarch-aware: with --sysroot it searches <sysroot>/usr/include/<triplet>
# and <sysroot>/usr/lib/<triplet>, exactly where dpkg -x put the arm64 packages.
set(CMAKE_SYSROOT ${SFC_ARM64_SYSROOT})
set(CMAKE_FIND_ROOT_PATH ${SFC_ARM64_SYSROOT})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)  # build tools (idlc) run on the build machine
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
set(ENV{PKG_CONFIG_SYSROOT_DIR} ${SFC_ARM64_SYSROOT})
set(ENV{PKG_CONFIG_LIBDIR} ${SFC_ARM64_SYSROOT}/usr/lib/${_sfc_triplet}/pkgconfig:${SFC_ARM64_SYSROOT}/usr/share/pkgconfig)
# No fused multiply-add contraction: GCC contracts a*b+c by default on aarch64 (x86-64 has no FMA
# without -march), which moved a few vertices of a simulated scan and flipped a segmentation test;
# with contraction off both architectures compute the same IEEE results.
set(CMAKE_C_FLAGS_INIT "-ffp-contract=off")
set(CMAKE_CXX_FLAGS_INIT "-ffp-contract=off")
# Shared libraries' own dependencies resolve in the sysroot at link time too.
set(CMAKE_EXE_LINKER_FLAGS_INIT "-Wl,-rpath-link,${SFC_ARM64_SYSROOT}/usr/lib/${_sfc_triplet}:${SFC_ARM64_SYSROOT}/lib/${_sfc_triplet}")
set(CMAKE_SHARED_LINKER_FLAGS_INIT ${CMAKE_EXE_LINKER_FLAGS_INIT})
set(CMAKE_MODULE_LINKER_FLAGS_INIT ${CMAKE_EXE_LINKER_FLAGS_INIT})

find_program(SFC_QEMU_AARCH64 NAMES qemu-aarch64 qemu-aarch64-static)
if(SFC_QEMU_AARCH64)
  # -L: qemu looks up the ELF interpreter and every library in the sysroot first.
  set(CMAKE_CROSSCOMPILING_EMULATOR ${SFC_QEMU_AARCH64} -L ${SFC_ARM64_SYSROOT})
  # The umockdev tests (tests/sensors/usb) get their preload library from qemu (-E sets it for the
  # arm64 program only), since their main cannot re-execute itself under qemu-user (the kernel does
  # not run arm64 programs without binfmt_misc). They run the sysroot's dynamic loader themselves
  # instead of -L: with -L qemu maps "/" itself to the sysroot, so libudev's openat("/", "sys")
  # would escape umockdev's emulated /sys and find no devices.
  set(SFC_UMOCKDEV_TEST_EMULATOR ${SFC_QEMU_AARCH64} -E LD_PRELOAD=libumockdev-preload.so.0
      ${SFC_ARM64_SYSROOT}/lib/ld-linux-aarch64.so.1
      --library-path ${SFC_ARM64_SYSROOT}/lib/${_sfc_triplet}:${SFC_ARM64_SYSROOT}/usr/lib/${_sfc_triplet})
endif()
