install(FILES fmatrix.1 fmsynth.1 fdiff.1 fmscore.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES libfm.3 DESTINATION ${CMAKE_INSTALL_MANDIR}/man3)
