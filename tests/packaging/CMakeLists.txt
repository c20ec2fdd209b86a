# Packaging tests (label `packaging`): the Debian packages built from this tree, extracted into a
# scratch root and run from there, installed with apt into a Debian 12 chroot (label `chroot`), and
# the systemd units checked by systemd-analyze.
find_program(SFC_DPKG_DEB dpkg-deb)
find_program(SFC_SYSTEMD_ANALYZE systemd-analyze)
# It packs what is already built (it never builds) and runs every shipped manifest, so it needs
# the whole tree, built for this machine: not with SFC_SKIP_PARTS, not when cross-compiling.
if(SFC_DPKG_DEB AND NOT SFC_SKIP_PARTS AND NOT CMAKE_CROSSCOMPILING)
  add_test(NAME packaging.debs_install_and_run
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_packages.sh ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/debs)
  set_tests_properties(packaging.debs_install_and_run PROPERTIES LABELS packaging TIMEOUT 600
                       RESOURCE_LOCK sfc_packages FIXTURES_SETUP sfc_debs)
  # The same packages installed with apt into a debootstrapped Debian 12 chroot, maintainer
  # scripts and all; it takes them from the test above (a fixture: `ctest -L chroot` runs both).
  # Skipped (77) when not root, without debootstrap or when the Debian mirror is unreachable.
  # The debootstrapped base is a fixture of its own, so it is made while the packages are packed.
  add_test(NAME packaging.chroot_base
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_chroot_install.sh --base-only ${PROJECT_BINARY_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/debs/out ${CMAKE_CURRENT_BINARY_DIR}/chroot/base)
  set_tests_properties(packaging.chroot_base PROPERTIES LABELS "packaging;chroot" TIMEOUT 600
                       SKIP_RETURN_CODE 77 FIXTURES_SETUP sfc_chroot_base RESOURCE_LOCK sfc_chroot)
  add_test(NAME packaging.chroot_apt_install
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_chroot_install.sh ${PROJECT_BINARY_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/debs/out ${CMAKE_CURRENT_BINARY_DIR}/chroot/run)
  set_tests_properties(packaging.chroot_apt_install PROPERTIES LABELS "packaging;chroot" TIMEOUT 600
                       SKIP_RETURN_CODE 77 FIXTURES_REQUIRED "sfc_debs;sfc_chroot_base" RESOURCE_LOCK sfc_chroot)
endif()
add_test(NAME packaging.systemd_units_verify
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_units.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:sfc-brick>
                 ${CMAKE_CURRENT_BINARY_DIR}/units)
set_tests_properties(packaging.systemd_units_verify PROPERTIES LABELS packaging SKIP_RETURN_CODE 77)

# The NCB brick's start-up to its first report (tests/bench/packaging), when its parts are built.
if(TARGET sfc_usb_emulation AND TARGET sfc-listen AND TARGET sfc_plugin_gmc_geiger AND TARGET sfc_plugin_dose_rate
   AND TARGET sfc_plugin_dds_publisher)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/bench/packaging ${CMAKE_CURRENT_BINARY_DIR}/bench)
endif()
