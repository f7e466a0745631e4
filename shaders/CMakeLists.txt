# Every *.comp file here is one kernel family. Its first line names the variants to build:
#   // odam-variants: portable cpu portable_f16
# Tags become defines: portable -> TIER_PORTABLE, cpu -> TIER_CPU, f16 -> FP16 (fp16 storage of
# every operand), w16 -> WEIGHTS_F16 (fp16 weights, fp32 activations), and the
# variant <family>_<tags> is embedded (e.g. gemm_portable_f16). Adding a shader file needs no
# CMake edit.
file(GLOB families CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.comp)
foreach(path ${families})
  get_filename_component(family ${path} NAME_WE)
  file(STRINGS ${path} first LIMIT_COUNT 1)
  if(NOT first MATCHES "^// odam-variants: (.+)$")
    message(FATAL_ERROR "${path}: the first line must be '// odam-variants: ...'")
  endif()
  string(REPLACE " " ";" variants "${CMAKE_MATCH_1}")
  foreach(v ${variants})
    string(REPLACE "_" ";" tags ${v})
    set(defines "")
    foreach(t ${tags})
      if(t STREQUAL "portable")
        list(APPEND defines TIER_PORTABLE)
      elseif(t STREQUAL "cpu")
        list(APPEND defines TIER_CPU)
      elseif(t STREQUAL "f16")
        list(APPEND defines FP16)
      elseif(t STREQUAL "w16")
        list(APPEND defines WEIGHTS_F16)
      else()
        message(FATAL_ERROR "${path}: unknown variant tag '${t}'")
      endif()
    endforeach()
    odam_shader(${family}_${v} ${family}.comp DEFINES ${defines})
  endforeach()
endforeach()
odam_embed_shaders(odam_shaders)
