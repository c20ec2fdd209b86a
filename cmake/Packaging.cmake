# Debian packages of the brick (CPack DEB), split the way a brick is assembled
# (docs/deployment.md):
#
#   install component   package               holds
#   host                sfc-brick             sfc-brick, sfc, the demo plugins (ticker, scale,
#                                             console), demo manifest, systemd units, udev rule
#   dev                 sfc-brick-dev         SDK headers, CMake package, plugin template, the
#                                             static libraries and their headers
#   ranger3d            sfc-brick-ranger3d    3D range plugins and tools, their manifests, scenes, calibration
#   ncb                 sfc-brick-ncb         gmc-geiger and the radiation plugins, NCB manifests
#   dds                 sfc-brick-dds         DDS publisher, sfc-listen, DDS XML configs
#
# Every install() rule names its component (configs/CMakeLists.txt splits the manifests by
# family); one left without goes to "Unspecified", which no package takes (tests/packaging checks
# that it stays empty).
#
#   cmake --build build --target package      # -> build/sfc-brick*_<version>_<arch>.deb

# The host finds its plugins at <bin>/../lib/sfc/plugins; a multiarch libdir would lose them.
if(NOT SFC_PLUGIN_INSTALL_DIR STREQUAL "lib/sfc/plugins")
  message(WARNING "Plugins install to ${SFC_PLUGIN_INSTALL_DIR}, but sfc-brick looks in <prefix>/lib/sfc/plugins: "
                  "configure the packages without -DCMAKE_INSTALL_PREFIX=/usr (CPack installs under /usr itself) "
                  "or set -DCMAKE_INSTALL_LIBDIR=lib")
endif()

set(_pkg ${PROJECT_SOURCE_DIR}/packaging)

# The service: units, the udev rule for the USB sensors, the system user (docs/deployment.md).
# They name /usr/bin/sfc-brick and /etc/sfc: they are for the packages, which install under /usr.
install(FILES ${_pkg}/systemd/sfc-brick.service ${_pkg}/systemd/sfc-brick@.service
        DESTINATION lib/systemd/system COMPONENT host)
install(FILES ${_pkg}/udev/60-sfc-brick.rules DESTINATION lib/udev/rules.d COMPONENT host)
install(FILES ${_pkg}/sysusers/sfc-brick.conf DESTINATION lib/sysusers.d COMPONENT host)

# CPACK_STRIP_FILES strips executables and shared objects; the static libraries of the SDK keep
# their debug info unless stripped here (RelWithDebInfo: ~220 MiB of archives with it, ~6 MiB without).
if(CMAKE_STRIP)
  install(CODE "
    if(CMAKE_INSTALL_DO_STRIP)
      file(GLOB _sfc_archives \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/*.a\")
      foreach(a IN LISTS _sfc_archives)
        execute_process(COMMAND \"${CMAKE_STRIP}\" --strip-debug \"\${a}\")
      endforeach()
    endif()" COMPONENT dev)
endif()

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME sfc-brick)
set(CPACK_PACKAGE_VENDOR "SFC Brick")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(SFC_PACKAGE_MAINTAINER "SFC Brick maintainers <sfc-brick@example.org>" CACHE STRING
    "Maintainer field of the Debian packages")
set(CPACK_PACKAGE_CONTACT ${SFC_PACKAGE_MAINTAINER})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY ${PROJECT_DESCRIPTION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)  # RelWithDebInfo builds carry debug info the brick does not need
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL host dev ranger3d ncb dds)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION misc)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_ENABLE_COMPONENT_DEPENDS ON)
if(CMAKE_CROSSCOMPILING AND CMAKE_SYSTEM_PROCESSOR MATCHES "^(aarch64|arm64)$")
  set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE arm64)
endif()

set(CPACK_DEBIAN_HOST_PACKAGE_NAME sfc-brick)
set(CPACK_COMPONENT_HOST_DESCRIPTION
    "Sensor brick runtime: host, demo plugins, systemd service\n"
    "sfc-brick runs a brick manifest of sensor, fusion and comms plugins, supervises them and\n"
    "reloads transactionally on SIGHUP. Includes the embedded demo brick and its plugins.")
# The postinst makes the service user with systemd-sysusers, else adduser (Debian policy: a
# maintainer script's tools must be depended on; a minimal root need not have adduser).
set(CPACK_DEBIAN_HOST_PACKAGE_DEPENDS "adduser | systemd-sysusers")
set(CPACK_DEBIAN_HOST_PACKAGE_CONTROL_EXTRA "${_pkg}/debian/postinst;${_pkg}/debian/prerm;${_pkg}/debian/postrm")
set(CPACK_DEBIAN_HOST_PACKAGE_CONTROL_STRICT_PERMISSION ON)

set(CPACK_DEBIAN_DEV_PACKAGE_NAME sfc-brick-dev)
set(CPACK_COMPONENT_DEV_DESCRIPTION
    "Sensor brick runtime: plugin SDK\n"
    "Headers of the plugin C ABI and C++ layer, the SfcBrick CMake package (find_package), the\n"
    "plugin template, and the algorithm libraries with their headers.")
set(CPACK_COMPONENT_DEV_DEPENDS host)
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS "nlohmann-json3-dev (>= 3.10), cmake (>= 3.25)")

set(CPACK_DEBIAN_RANGER3D_PACKAGE_NAME sfc-brick-ranger3d)
set(CPACK_COMPONENT_RANGER3D_DESCRIPTION
    "Sensor brick runtime: 3D range plugins\n"
    "Scanner simulator, USB and replay scanners, range mesh, segmentation, superquadric fit and\n"
    "anomaly plugins, the sfc toolbox's 3D tools, the 3D range manifests and their data.")
set(CPACK_COMPONENT_RANGER3D_DEPENDS host)

set(CPACK_DEBIAN_NCB_PACKAGE_NAME sfc-brick-ncb)
set(CPACK_COMPONENT_NCB_DESCRIPTION
    "Sensor brick runtime: NCB (radiation) plugins\n"
    "GMC Geiger counter sensor and the dose-rate and alarm plugins, with the NCB manifests.")
set(CPACK_COMPONENT_NCB_DEPENDS host)

set(CPACK_DEBIAN_DDS_PACKAGE_NAME sfc-brick-dds)
set(CPACK_COMPONENT_DDS_DESCRIPTION
    "Sensor brick runtime: DDS communications\n"
    "The DDS publisher plugin (Cyclone DDS), the sfc-listen subscriber tool and DDS configs.")
set(CPACK_COMPONENT_DDS_DEPENDS host)

include(CPack)

if(BUILD_TESTING)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/packaging ${PROJECT_BINARY_DIR}/tests/packaging)
endif()
