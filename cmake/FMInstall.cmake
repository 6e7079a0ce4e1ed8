# Installation: the libraries, the headers, pkg-config's fmatrix.pc and the
# relocatable CMake package FMatrix (target FMatrix::fmatrix).
include(CMakePackageConfigHelpers)

set(FM_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/FMatrix)

install(TARGETS fmatrix fmatrix_static EXPORT FMatrixTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${FM_PUBLIC_HEADERS}
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/fmatrix)

install(EXPORT FMatrixTargets NAMESPACE FMatrix::
  FILE FMatrixTargets.cmake DESTINATION ${FM_CMAKE_DIR})
configure_package_config_file(
  ${PROJECT_SOURCE_DIR}/cmake/FMatrixConfig.cmake.in
  ${PROJECT_BINARY_DIR}/FMatrixConfig.cmake
  INSTALL_DESTINATION ${FM_CMAKE_DIR})
write_basic_package_version_file(
  ${PROJECT_BINARY_DIR}/FMatrixConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/FMatrixConfig.cmake
              ${PROJECT_BINARY_DIR}/FMatrixConfigVersion.cmake
  DESTINATION ${FM_CMAKE_DIR})

# pkg-config: prefix relative to the .pc file, so the tree can move.
file(RELATIVE_PATH FM_PC_TO_PREFIX "/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/")
string(REGEX REPLACE "/$" "" FM_PC_TO_PREFIX "${FM_PC_TO_PREFIX}")
configure_file(${PROJECT_SOURCE_DIR}/cmake/fmatrix.pc.in
  ${PROJECT_BINARY_DIR}/fmatrix.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/fmatrix.pc
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE ${PROJECT_SOURCE_DIR}/README.md
  DESTINATION ${CMAKE_INSTALL_DOCDIR})
