# Generated documentation of the chanfrac executable, run at build time (cmake/install.cmake):
#   -DMODE=completion -DCHANFRAC=exe -DOUTPUT=file   bash completion script (`chanfrac completion bash`)
#   -DMODE=man -DCHANFRAC=exe -DHELP2MAN=exe -DINCLUDE=docs/man/chanfrac.h2m -DOUTPUT=chanfrac.1
#       man page by help2man from `chanfrac --help` and `--version`, plus a COMMANDS section holding the
#       --help of every command (`chanfrac completion commands`), so the page cannot drift from the code.
if(MODE STREQUAL "completion")
  execute_process(COMMAND ${CHANFRAC} completion bash OUTPUT_FILE ${OUTPUT} RESULT_VARIABLE rc)
  if(rc)
    message(FATAL_ERROR "${CHANFRAC} completion bash failed: ${rc}")
  endif()
  return()
endif()

execute_process(COMMAND ${CHANFRAC} completion commands OUTPUT_VARIABLE paths RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "${CHANFRAC} completion commands failed: ${rc}")
endif()
file(READ ${INCLUDE} include_text)
string(APPEND include_text "\n[COMMANDS]\nEvery command's own --help:\n")
string(REPLACE "\n" ";" paths "${paths}")
foreach(path IN LISTS paths)
  if(path STREQUAL "")
    continue()
  endif()
  string(REPLACE " " ";" words "${path}")
  execute_process(COMMAND ${CHANFRAC} ${words} --help OUTPUT_VARIABLE help RESULT_VARIABLE rc)
  if(rc)
    message(FATAL_ERROR "${CHANFRAC} ${path} --help failed: ${rc}")
  endif()
  # roff: backslashes escaped, lines that start with . or ' protected.
  string(REPLACE "\\" "\\e" help "${help}")
  string(REGEX REPLACE "(^|\n)([.'])" "\\1\\\\&\\2" help "${help}")
  string(APPEND include_text ".SS \"chanfrac ${path}\"\n.nf\n${help}.fi\n")
endforeach()
get_filename_component(dir ${OUTPUT} DIRECTORY)
file(WRITE ${dir}/chanfrac.h2m "${include_text}")
execute_process(COMMAND ${HELP2MAN} --no-info --section=1 --include=${dir}/chanfrac.h2m
                        "--name=design channel-fracturing treatments" --output=${OUTPUT} ${CHANFRAC}
                RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "help2man failed: ${rc}")
endif()
