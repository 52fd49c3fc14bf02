# Installs the build into PREFIX (a folder of its own, emptied first) and runs the installed
# rosto there, with the environment's data overrides removed: visemes (the tables), normalize
# (the normaliser's words), render --contact-sheet (the built-in presenter).
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX}
                RESULT_VARIABLE status OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "install failed: ${err}")
endif()
foreach(expected bin/rosto share/rosto/config/phonetics/pt-br.visemes
                 share/rosto/config/speech/pt-br.normalizer share/rosto/presenter/manifest.txt)
  if(NOT EXISTS ${PREFIX}/${expected})
    message(FATAL_ERROR "not installed: ${expected}")
  endif()
endforeach()
if(IS_SYMLINK ${PREFIX}/share/rosto/config)
  message(FATAL_ERROR "share/rosto/config is a link into the source tree, not a copy")
endif()
set(run ${CMAKE_COMMAND} -E env --unset=ROSTO_CONFIG_DIR --unset=ROSTO_PRESENTER_DIR
        ${PREFIX}/bin/rosto)
execute_process(COMMAND ${run} visemes --phones ${SAMPLE} RESULT_VARIABLE status
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0 OR NOT out MATCHES "^start_ms\tduration_ms\tphone\tviseme\timage\n0\t120\t#")
  message(FATAL_ERROR "installed visemes: status ${status}\n${out}\n${err}")
endif()
execute_process(COMMAND ${run} normalize "R$ 2,50" RESULT_VARIABLE status OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT status EQUAL 0 OR NOT out STREQUAL "dois reais e cinquenta centavos\n")
  message(FATAL_ERROR "installed normalize: status ${status}\n${out}\n${err}")
endif()
execute_process(COMMAND ${run} render --contact-sheet ${PREFIX}/sheet.png RESULT_VARIABLE status
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0 OR NOT EXISTS ${PREFIX}/sheet.png)
  message(FATAL_ERROR "installed render: status ${status}\n${out}\n${err}")
endif()
file(REMOVE_RECURSE ${PREFIX})
