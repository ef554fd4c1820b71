# Installs shadowfit::core for engines: headers, the library, its GLSL, the API pages, a CMake
# package (find_package(shadowfit 0.4); SameMinorVersion: a 0.x minor may break the API) and
# pkg-config's shadowfit.pc; `make package` makes the Debian package libshadowfit-dev of the same
# files (CPack). The testbed is not installed.
include(CMakePackageConfigHelpers)

set(SHADOWFIT_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/shadowfit)
set(SHADOWFIT_INSTALL_GLSLDIR ${CMAKE_INSTALL_DATADIR}/shadowfit/glsl)

install(TARGETS shadowfit_core EXPORT shadowfitTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev)
install(DIRECTORY include/shadowfit DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT dev)
# The GLSL keeps its include names: an engine adds share/shadowfit/glsl to its #include search path
# and writes #include "shadowfit/lookup.glsl" (or lets LightFitter::preprocess resolve it).
install(DIRECTORY shaders/shadowfit DESTINATION ${SHADOWFIT_INSTALL_GLSLDIR} COMPONENT dev)
install(FILES include/shadowfit/gpu_contract.h DESTINATION ${SHADOWFIT_INSTALL_GLSLDIR}/shadowfit COMPONENT dev)
# The API reference of the public headers (Doxygen, warnings are errors), built with the library
# whenever Doxygen is installed (a Debian package the bootstrap installs), and installed with it.
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  file(GLOB SHADOWFIT_PUBLIC_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/shadowfit/*)
  add_custom_command(
    OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/docs/html/index.html
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/docs
    COMMAND ${CMAKE_COMMAND} -E env SHADOWFIT_DOCS_OUT=${CMAKE_CURRENT_BINARY_DIR}/docs ${DOXYGEN_EXECUTABLE} docs/Doxyfile
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
    DEPENDS docs/Doxyfile README.md ${SHADOWFIT_PUBLIC_HEADERS}
    COMMENT "shadowfit API reference (Doxygen)")
  add_custom_target(shadowfit_docs ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/docs/html/index.html)
  install(DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/docs/html/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/api COMPONENT dev)
else()
  message(WARNING "shadowfit: Doxygen not found; the API reference is neither built nor installed (apt install doxygen)")
endif()
install(EXPORT shadowfitTargets NAMESPACE shadowfit:: DESTINATION ${SHADOWFIT_INSTALL_CMAKEDIR} COMPONENT dev)

configure_package_config_file(cmake/shadowfitConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/shadowfitConfig.cmake
                              INSTALL_DESTINATION ${SHADOWFIT_INSTALL_CMAKEDIR}
                              PATH_VARS SHADOWFIT_INSTALL_GLSLDIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/shadowfitConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)  # 0.x: minor versions may break the API
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/shadowfitConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/shadowfitConfigVersion.cmake
        DESTINATION ${SHADOWFIT_INSTALL_CMAKEDIR} COMPONENT dev)

# Relocatable: the prefix is found from the .pc file's own folder (cmake --install --prefix anywhere).
file(RELATIVE_PATH SHADOWFIT_PC_TO_PREFIX /root/${CMAKE_INSTALL_LIBDIR}/pkgconfig /root)
string(REGEX REPLACE "/$" "" SHADOWFIT_PC_TO_PREFIX "${SHADOWFIT_PC_TO_PREFIX}")
configure_file(cmake/shadowfit.pc.in ${CMAKE_CURRENT_BINARY_DIR}/shadowfit.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/shadowfit.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig COMPONENT dev)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME libshadowfit-dev)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "shadowfit developers <shadowfit@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "view-adaptive shadow mapping for OpenGL 4.5 (static library, headers, GLSL)")
set(CPACK_DEBIAN_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libglm-dev, libepoxy-dev")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEB_COMPONENT_INSTALL OFF)
set(CPACK_COMPONENTS_ALL dev)
set(CPACK_INSTALL_CMAKE_PROJECTS "${CMAKE_CURRENT_BINARY_DIR};${PROJECT_NAME};dev;/")
include(CPack)
