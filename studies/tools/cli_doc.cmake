# Writes OUT with what `PROG help ARG` prints: the man page (ARG --man) or the bash completion
# (ARG --bash-completion), both generated from the program's command table. The program also
# checks the table there, so a table whose usage and options have drifted apart fails the build.
# usage: cmake -DPROG=<cutdrive> -DARG=<--man|--bash-completion> -DOUT=<file> -P cli_doc.cmake
execute_process(COMMAND ${PROG} help ${ARG} OUTPUT_FILE ${OUT}.tmp RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  file(REMOVE ${OUT}.tmp)
  message(FATAL_ERROR "${PROG} help ${ARG} failed (${rc})")
endif()
file(RENAME ${OUT}.tmp ${OUT})
