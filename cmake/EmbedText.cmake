# Build-time text embedding, the counterpart of cmake/EmbedShaders.cmake for the viewer's page,
# scripts and licence notices.
#
# odam_embed_text(OUTPUT NAMESPACE ns ENTRIES name1 file1 [name2 file2 ...]) writes OUTPUT, a C++
# file defining `const std::string_view ns::name` for every entry, holding the file's bytes.
# It is regenerated whenever one of the files changes. Declare the names in a header by hand.
set(ODAM_EMBED_TEXT_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/embed_text_script.cmake)

function(odam_embed_text OUTPUT)
  cmake_parse_arguments(ARG "" "NAMESPACE" "ENTRIES" ${ARGN})
  list(LENGTH ARG_ENTRIES n)
  math(EXPR odd "${n} % 2")
  if(n EQUAL 0 OR odd)
    message(FATAL_ERROR "odam_embed_text: ENTRIES takes name/file pairs")
  endif()
  set(files "")
  math(EXPR last "${n} - 1")
  foreach(i RANGE 1 ${last} 2)
    list(GET ARG_ENTRIES ${i} f)
    list(APPEND files ${f})
  endforeach()
  string(REPLACE ";" "|" entries "${ARG_ENTRIES}")
  add_custom_command(
    OUTPUT ${OUTPUT}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${OUTPUT} -DNAMESPACE=${ARG_NAMESPACE} "-DENTRIES=${entries}"
            -P ${ODAM_EMBED_TEXT_SCRIPT}
    DEPENDS ${files} ${ODAM_EMBED_TEXT_SCRIPT}
    COMMENT "embed text ${ARG_NAMESPACE}"
    VERBATIM)
endfunction()
