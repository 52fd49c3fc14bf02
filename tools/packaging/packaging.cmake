# What an installed terminal gets beyond bin/ and share/rosto/ (app/cli): the manual, the
# operator's files in /etc/rosto, the systemd service and its user; and the Debian package
# (cpack -G DEB in the build folder, or tools/package.sh).
set(ROSTO_PACKAGING_DIR ${CMAKE_CURRENT_LIST_DIR})

# rosto(1) from the program's own help, so it never drifts.
set(ROSTO_MAN_PAGE ${CMAKE_BINARY_DIR}/share/man/man1/rosto.1.gz)
add_custom_command(
  OUTPUT ${ROSTO_MAN_PAGE}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/share/man/man1
  COMMAND bash ${ROSTO_PACKAGING_DIR}/../man-page.sh $<TARGET_FILE:rosto> > ${CMAKE_BINARY_DIR}/rosto.1
  COMMAND gzip -9nf ${CMAKE_BINARY_DIR}/rosto.1
  COMMAND ${CMAKE_COMMAND} -E rename ${CMAKE_BINARY_DIR}/rosto.1.gz ${ROSTO_MAN_PAGE}
  DEPENDS rosto ${ROSTO_PACKAGING_DIR}/../man-page.sh
  COMMENT "Writing the manual rosto(1) from the program's help")
add_custom_target(man_page ALL DEPENDS ${ROSTO_MAN_PAGE})
install(FILES ${ROSTO_MAN_PAGE} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

configure_file(${ROSTO_PACKAGING_DIR}/changelog.in ${CMAKE_BINARY_DIR}/packaging/changelog @ONLY)
set(ROSTO_CHANGELOG ${CMAKE_BINARY_DIR}/packaging/changelog.gz)
add_custom_command(
  OUTPUT ${ROSTO_CHANGELOG}
  COMMAND gzip -9nc ${CMAKE_BINARY_DIR}/packaging/changelog > ${ROSTO_CHANGELOG}
  DEPENDS ${CMAKE_BINARY_DIR}/packaging/changelog)
add_custom_target(changelog ALL DEPENDS ${ROSTO_CHANGELOG})
install(FILES ${ROSTO_PACKAGING_DIR}/copyright ${ROSTO_CHANGELOG}
        DESTINATION ${CMAKE_INSTALL_DOCDIR})

# The operator's files and the service go where the system looks for them: /etc/rosto and
# /lib/systemd/system for a program in /usr (the package), PREFIX/etc/rosto and
# PREFIX/lib/systemd/system otherwise. Decided when installing, so `cmake --install --prefix
# DIR` never writes outside DIR.
install(CODE "
  if(CMAKE_INSTALL_PREFIX STREQUAL \"/usr\")
    set(root \"\")
  else()
    set(root \"\${CMAKE_INSTALL_PREFIX}\")
  endif()
  file(INSTALL \"${PROJECT_SOURCE_DIR}/config/settings.conf\" \"${PROJECT_SOURCE_DIR}/config/kiosk.conf\"
       \"${PROJECT_SOURCE_DIR}/config/wording.conf\" DESTINATION \"\${root}/etc/rosto\")
  file(INSTALL \"${PROJECT_SOURCE_DIR}/config/scripts/\" DESTINATION \"\${root}/etc/rosto/scripts\")
  file(INSTALL \"${ROSTO_PACKAGING_DIR}/rosto-kiosk.service\"
       DESTINATION \"\${root}/lib/systemd/system\")
")
install(FILES ${ROSTO_PACKAGING_DIR}/rosto.sysusers DESTINATION lib/sysusers.d RENAME rosto.conf)

# The Debian package: dependencies computed from the binary's libraries (dpkg-shlibdeps), the
# operator's files as conffiles (an upgrade never overwrites what the operator changed).
file(GLOB_RECURSE ROSTO_SCRIPTS RELATIVE ${PROJECT_SOURCE_DIR}/config/scripts
     ${PROJECT_SOURCE_DIR}/config/scripts/*)
set(ROSTO_CONFFILES "/etc/rosto/settings.conf\n/etc/rosto/kiosk.conf\n/etc/rosto/wording.conf\n")
foreach(script IN LISTS ROSTO_SCRIPTS)
  string(APPEND ROSTO_CONFFILES "/etc/rosto/scripts/${script}\n")
endforeach()
file(WRITE ${CMAKE_BINARY_DIR}/packaging/conffiles "${ROSTO_CONFFILES}")
foreach(script postinst prerm postrm)
  file(COPY ${ROSTO_PACKAGING_DIR}/${script} DESTINATION ${CMAKE_BINARY_DIR}/packaging
       FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
                        WORLD_READ WORLD_EXECUTE)
endforeach()

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME rosto)
set(CPACK_PACKAGE_VENDOR "The Rosto developers")
set(CPACK_PACKAGE_CONTACT "Rosto developers <rosto@example.org>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "talking photographic attendant for self-service kiosks")
set(CPACK_PACKAGE_DESCRIPTION
    "Rosto puts a real-looking face on the screen of a self-service kiosk (bank\nmachines, check-in terminals, medical desks). It speaks Brazilian Portuguese\nwith eSpeak NG, its lips in sync with the voice, and guides the customer\nthrough a dialogue script by touch or keypad, offline on the terminal's CPU.\nThe rosto-kiosk service runs it full screen at boot.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SECTION misc)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
# Read at run time, not linked: the screen's font, eSpeak NG's voices, and (for build-base) dlib's
# landmark model; systemd-sysusers makes the service's user.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "fonts-dejavu-core, espeak-ng-data, systemd")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libdlib-data")
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA
    ${CMAKE_BINARY_DIR}/packaging/conffiles ${CMAKE_BINARY_DIR}/packaging/postinst
    ${CMAKE_BINARY_DIR}/packaging/prerm ${CMAKE_BINARY_DIR}/packaging/postrm)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_STRIP_FILES ON)
include(CPack)
