set(FM_PUBLIC_HEADERS fmatrix.h fm_base.h fm_options.h fm_estimator.h
                      fm_geometry.h fm_synth.h fm_report.h fm_reconstruct.h)
set(FM_SOURCES contrario.c correction.c criteria.c estimate.c estimator.c
               geometry.c
               iterative.c linalg.c linear.c lm.c local_opt.c mestimator.c minimal.c mixture.c
               nlopt_min.c normalize.c options.c options_table.c param.c planar.c
               polynomial.c projection.c rank2.c refine.c result.c rng.c
               robust.c sampler.c score.c search.c sevenpoint.c status.c subsets.c
               synth.c report.c
               uncertainty.c monte_carlo.c confidence.c fdiff.c gric.c
               cameras.c triangulate.c basis.c affine.c affine_ransac.c)

# One set of objects, built position-independent, for both libraries.
add_library(fmatrix_objects OBJECT ${FM_SOURCES})
set_target_properties(fmatrix_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_definitions(fmatrix_objects PRIVATE FM_BUILDING_LIBRARY)
target_include_directories(fmatrix_objects PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(fmatrix_objects PRIVATE fm_warnings
  PkgConfig::FM_LAPACKE PkgConfig::FM_CMINPACK PkgConfig::FM_NLOPT
  Threads::Threads)

set(FM_DEPENDENCIES PkgConfig::FM_LAPACKE PkgConfig::FM_CMINPACK
                    PkgConfig::FM_NLOPT Threads::Threads)
if(FM_LIBM)
  list(APPEND FM_DEPENDENCIES m) # by name: the exported target stays relocatable
endif()

add_library(fmatrix SHARED $<TARGET_OBJECTS:fmatrix_objects>)
add_library(fmatrix_static STATIC $<TARGET_OBJECTS:fmatrix_objects>)
foreach(target fmatrix fmatrix_static)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/fmatrix>)
endforeach()
target_link_libraries(fmatrix PRIVATE ${FM_DEPENDENCIES})
target_link_libraries(fmatrix_static PUBLIC ${FM_DEPENDENCIES})
target_compile_definitions(fmatrix_static INTERFACE FM_STATIC_DEFINE)
set_target_properties(fmatrix PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${FM_VERSION_MAJOR}
  EXPORT_NAME fmatrix)
set_target_properties(fmatrix_static PROPERTIES
  OUTPUT_NAME fmatrix EXPORT_NAME fmatrix_static)
add_library(FMatrix::fmatrix ALIAS fmatrix)
add_library(FMatrix::fmatrix_static ALIAS fmatrix_static)

include(${PROJECT_SOURCE_DIR}/cmake/FMInstall.cmake)
