# Where `cmake --install` puts lauvsim's files (GNUInstallDirs), and how the
# installed files learn those paths.
#
# Destinations stay relative to the prefix wherever GNUInstallDirs makes them
# so, so `cmake --install BUILD --prefix DIR` moves them. For the prefix /usr
# (a Debian package) GNUInstallDirs puts the configuration in /etc, not
# /usr/etc: that destination is absolute and only DESTDIR= moves it.
# Included by each folder that installs files (variables are per folder).
include(GNUInstallDirs)

function(_lauv_prefix_relative out name)
  if(CMAKE_INSTALL_FULL_${name} STREQUAL "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_${name}}")
    set(${out} "${CMAKE_INSTALL_${name}}" PARENT_SCOPE)
  else()
    set(${out} "${CMAKE_INSTALL_FULL_${name}}" PARENT_SCOPE)
  endif()
endfunction()
_lauv_prefix_relative(LAUV_INSTALL_SYSCONFDIR SYSCONFDIR)

# systemd searches /usr/local/lib/... as well as /usr/lib/..., so these stay
# below the prefix (not CMAKE_INSTALL_LIBDIR: no multiarch triplet here).
set(LAUV_INSTALL_UNITDIR "lib/systemd/system" CACHE STRING "systemd system units, below the prefix")
set(LAUV_INSTALL_SYSUSERSDIR "lib/sysusers.d" CACHE STRING "sysusers.d files, below the prefix")
set(LAUV_INSTALL_TMPFILESDIR "lib/tmpfiles.d" CACHE STRING "tmpfiles.d files, below the prefix")

set(LAUV_INSTALL_CONFIGDIR "${LAUV_INSTALL_SYSCONFDIR}/lauvsim")  # lauvsimd.yaml, vehicles/
set(LAUV_INSTALL_DEFAULTDIR "${LAUV_INSTALL_SYSCONFDIR}/default") # Debian's /etc/default
set(LAUV_INSTALL_SCENARIODIR "${CMAKE_INSTALL_DATADIR}/lauvsim/scenarios")

# The files in the tree name the Debian paths (/usr/sbin/lauvsimd,
# /etc/lauvsim/...), so they read and check as they are on the vehicle.
# lauv_install_rendered() installs a copy with those paths changed to the
# configured ones: an identical copy for the prefix /usr.
set(_lauv_path_map
  "/usr/sbin/lauvsimd" "${CMAKE_INSTALL_FULL_SBINDIR}/lauvsimd"
  "/etc/lauvsim/" "${CMAKE_INSTALL_FULL_SYSCONFDIR}/lauvsim/"
  "/etc/default/lauvsimd" "${CMAKE_INSTALL_FULL_SYSCONFDIR}/default/lauvsimd"
  "/usr/share/lauvsim/scenarios" "${CMAKE_INSTALL_FULL_DATADIR}/lauvsim/scenarios"
  "/usr/share/doc/lauvsim" "${CMAKE_INSTALL_FULL_DOCDIR}")

# lauv_install_rendered(SOURCE DESTINATION NAME COMPONENT [REPLACE from to ...])
function(lauv_install_rendered source destination name component)
  file(READ "${source}" text)
  set(pairs ${_lauv_path_map} ${ARGN})
  list(LENGTH pairs n)
  math(EXPR last "${n} - 1")
  foreach(i RANGE 0 ${last} 2)
    math(EXPR j "${i} + 1")
    list(GET pairs ${i} from)
    list(GET pairs ${j} to)
    string(REPLACE "${from}" "${to}" text "${text}")
  endforeach()
  set(out "${CMAKE_CURRENT_BINARY_DIR}/rendered/${name}")
  set(old "")
  if(EXISTS "${out}")
    file(READ "${out}" old)
  endif()
  if(NOT old STREQUAL text)
    file(WRITE "${out}" "${text}")
  endif()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${source}")
  install(FILES "${out}" DESTINATION "${destination}" COMPONENT ${component})
endfunction()
