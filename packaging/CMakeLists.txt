# Install rules, desktop integration and the Debian package (CPack DEB), plus the `docs` target
# that makes the user guide's screenshots from the built programs.
#
# Installed tree (prefix /usr in the .deb; any prefix with `cmake --install BUILD --prefix P`):
#   bin/davit, bin/davit-cli
#   share/davit/                      resources/ (demo study, vessels, hulls); core/base/paths.cpp
#                                     finds <exe>/../share/davit/demo
#   share/applications/ID.desktop     desktop entry, handler of application/x-davit-study
#   share/mime/packages/ID.xml        MIME type of study files (*.davit, JSON inside)
#   share/metainfo/ID.metainfo.xml    AppStream metadata
#   share/icons/hicolor/{scalable,NxN}/apps/ID.{svg,png}   icon; PNGs rendered at build time
#   share/man/man1/davit.1.gz, davit-cli.1.gz
#   share/doc/davit/                  copyright (Debian format: GPL-3.0-or-later, S175 offsets
#                                     MIT), CHANGELOG.md, user-guide.md, cli.md
# Debian's file triggers (shared-mime-info, desktop-file-utils, hicolor icon cache) update the
# system databases on installation, so the package needs no maintainer scripts.

include(GNUInstallDirs)
# Debian: /usr/share/doc/<package>, not GNUInstallDirs' share/doc/<PROJECT_NAME>.
set(DAVIT_DOC_DIR ${CMAKE_INSTALL_DATADIR}/doc/davit)

# The id is a placeholder until the project has a domain: a real reverse-DNS id is set here (or
# with -DDAVIT_APP_ID=org.example.Davit); every file name and reference follows it.
set(DAVIT_APP_ID "invalid.example.Davit" CACHE STRING
    "Reverse-DNS application id (desktop file, metainfo, icon name)")
# Licence of the product (SPDX). Davit links Qt Charts, which Qt licenses for open source only
# under GPL-3.0 (/usr/share/doc/libqt6charts6/copyright), so Davit is GPL-3.0-or-later: LICENSE
# (full text), the metainfo, the Debian copyright file and CPack say so.
set(DAVIT_LICENSE_SPDX "GPL-3.0-or-later")
# Date of the release in CHANGELOG.md (metainfo <release date>, man page footer).
set(DAVIT_RELEASE_DATE "2026-12-13")

set(_gen ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${_gen})

# --- resources: the demo study, vessels and hulls --------------------------------------------
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/ DESTINATION ${CMAKE_INSTALL_DATADIR}/davit
        PATTERN ".keep" EXCLUDE)

# --- desktop entry, MIME type, metainfo ------------------------------------------------------
configure_file(desktop/davit.desktop.in ${_gen}/${DAVIT_APP_ID}.desktop @ONLY)
configure_file(desktop/davit.metainfo.xml.in ${_gen}/${DAVIT_APP_ID}.metainfo.xml @ONLY)
install(FILES ${_gen}/${DAVIT_APP_ID}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${_gen}/${DAVIT_APP_ID}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES desktop/davit-mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages
        RENAME ${DAVIT_APP_ID}.xml)

# --- icon: the app's SVG (resources/icons) and PNG sizes drawn from it with Qt Svg ------------
set(DAVIT_ICON_SVG ${PROJECT_SOURCE_DIR}/resources/icons/davit.svg)
if(NOT EXISTS ${DAVIT_ICON_SVG})
  set(DAVIT_ICON_SVG ${CMAKE_CURRENT_SOURCE_DIR}/icons/davit.svg)
endif()
set(DAVIT_ICON_SIZES 16 22 24 32 48 64 128 256)
if(NOT EXISTS ${DAVIT_ICON_SVG})
  message(WARNING "No application icon (resources/icons/davit.svg): the package has no icon")
elseif(TARGET Qt6::Svg AND TARGET Qt6::Gui)
  install(FILES ${DAVIT_ICON_SVG} DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps
          RENAME ${DAVIT_APP_ID}.svg)
  add_executable(davit_render_icon tools/render_icon.cpp)
  target_link_libraries(davit_render_icon PRIVATE Qt6::Gui Qt6::Svg)
  davit_set_warnings(davit_render_icon)
  set(_pngs)
  string(JOIN ", " _sizes_text ${DAVIT_ICON_SIZES})
  foreach(s IN LISTS DAVIT_ICON_SIZES)
    list(APPEND _pngs ${_gen}/icons/${s}x${s}/${DAVIT_APP_ID}.png)
  endforeach()
  add_custom_command(
    OUTPUT ${_pngs}
    COMMAND davit_render_icon ${DAVIT_ICON_SVG} ${_gen}/icons ${DAVIT_APP_ID} ${DAVIT_ICON_SIZES}
    DEPENDS davit_render_icon ${DAVIT_ICON_SVG}
    COMMENT "Rendering the Davit icon to PNG (${_sizes_text} px)"
    VERBATIM)
  add_custom_target(davit_icons ALL DEPENDS ${_pngs})
  foreach(s IN LISTS DAVIT_ICON_SIZES)
    install(FILES ${_gen}/icons/${s}x${s}/${DAVIT_APP_ID}.png
            DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${s}x${s}/apps)
  endforeach()
endif()

# --- man pages (hand-written roff; version and date from the project) ------------------------
find_program(GZIP_PROGRAM gzip REQUIRED)
set(_mans)
foreach(page davit davit-cli)
  configure_file(man/${page}.1.in ${_gen}/man/${page}.1 @ONLY)
  add_custom_command(
    OUTPUT ${_gen}/man/${page}.1.gz
    COMMAND ${GZIP_PROGRAM} -9 -n -c ${_gen}/man/${page}.1 > ${_gen}/man/${page}.1.gz
    DEPENDS ${_gen}/man/${page}.1
    COMMENT "Compressing man page ${page}.1")
  list(APPEND _mans ${_gen}/man/${page}.1.gz)
endforeach()
add_custom_target(davit_man ALL DEPENDS ${_mans})
install(FILES ${_mans} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

# --- documentation ----------------------------------------------------------------------------
# Debian policy 12.5: the copyright file in /usr/share/doc/<package>.
install(FILES debian/copyright DESTINATION ${DAVIT_DOC_DIR})
foreach(doc CHANGELOG.md docs/user-guide.md docs/cli.md)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${doc})
    install(FILES ${PROJECT_SOURCE_DIR}/${doc} DESTINATION ${DAVIT_DOC_DIR})
  endif()
endforeach()
# The guide's pictures (made by the docs targets; absent in a fresh checkout until then).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/images DESTINATION ${DAVIT_DOC_DIR} OPTIONAL
        FILES_MATCHING PATTERN "*.png")

# tests/packaging (configured before this folder) packs what these targets make.
if(TARGET test_packaging)
  add_dependencies(test_packaging davit_man)
  if(TARGET davit_icons)
    add_dependencies(test_packaging davit_icons)
  endif()
endif()

# --- docs: the user guide's screenshots, made by the built programs ----------------------------
# cmake --build BUILD --target docs  writes docs/images/*.png (needs xvfb-run for the 3D view).
include(${CMAKE_CURRENT_SOURCE_DIR}/docs.cmake)

# --- CPack: Debian package ---------------------------------------------------------------------
set(CPACK_GENERATOR "DEB")
set(CPACK_PACKAGE_NAME "davit")
set(CPACK_PACKAGE_VENDOR "The Davit developers")
set(CPACK_PACKAGE_CONTACT "Davit maintainers <davit@example.invalid>")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_HOMEPAGE_URL "${PROJECT_HOMEPAGE_URL}")
set(CPACK_RESOURCE_FILE_LICENSE "${PROJECT_SOURCE_DIR}/LICENSE")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_PRIORITY "optional")
# The Debian description: CPack puts CPACK_PACKAGE_DESCRIPTION_SUMMARY on the first line and
# indents this text below it ("\n\n" becomes a " ." paragraph break).
set(CPACK_PACKAGE_DESCRIPTION
    "Davit helps naval architects decide whether a small boat (a 9 m RHIB) can\n\
be launched from or recovered to a ship by crane in a given sea, at a given\n\
ship speed and heading. It solves the motions of the ship and the boat\n\
together with a panel method, combines them with a wave spectrum and shows\n\
seven launch-and-recovery parameters as colour polar plots, alone and with\n\
interaction.\n\n\
The package holds the desktop application davit, the command-line tool\n\
davit-cli, their man pages and the demo study.")
# Shared libraries are found by dpkg-shlibdeps; the Qt plugins loaded at run time are not
# (platforms, SVG icons and images, SQLite driver): notes/vtk-in-qt6.md.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "qt6-qpa-plugins, libqt6sql6-sqlite, libqt6svg6")
# Mesa's drivers for the 3D view on machines without a vendor OpenGL driver.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libgl1-mesa-dri")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "xvfb")
set(CPACK_SOURCE_GENERATOR "TGZ")
set(CPACK_SOURCE_IGNORE_FILES "/build/;/out/;/\\\\.git/")
include(CPack)
