# Stages and packs the Octave package: cmake -DSOURCE=... -DDEST=...
# -DVERSION=... -DDESCRIPTION=... -P package.cmake
set(stage ${DEST}/fmatrix-${VERSION})
file(REMOVE_RECURSE ${stage})
file(MAKE_DIRECTORY ${stage}/inst ${stage}/src)
file(COPY ${DESCRIPTION} DESTINATION ${stage})
file(RENAME ${stage}/DESCRIPTION.out ${stage}/DESCRIPTION)
file(COPY ${SOURCE}/octave/INDEX DESTINATION ${stage})
file(COPY ${SOURCE}/LICENSE DESTINATION ${stage})
file(RENAME ${stage}/LICENSE ${stage}/COPYING)
file(GLOB m_files ${SOURCE}/octave/inst/*.m)
file(COPY ${m_files} DESTINATION ${stage}/inst)
file(GLOB src_files ${SOURCE}/octave/src/*.c ${SOURCE}/octave/src/*.h
                    ${SOURCE}/octave/src/Makefile)
file(COPY ${src_files} DESTINATION ${stage}/src)
execute_process(COMMAND ${CMAKE_COMMAND} -E tar czf fmatrix-${VERSION}.tar.gz
                        fmatrix-${VERSION}
                WORKING_DIRECTORY ${DEST} RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "could not pack the Octave package")
endif()
