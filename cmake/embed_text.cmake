# embed_text.cmake: writes OUT, a C file defining NAME[] (and NAME_size) with the text of IN.
file(READ ${IN} hex HEX)
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," hex "${hex}")
set(body "/* generated from ${IN} by cmake/embed_text.cmake */\n#include <stddef.h>\n")
string(APPEND body "extern const char ${NAME}[];\nextern const size_t ${NAME}_size;\n")
string(APPEND body "const char ${NAME}[] = {${hex}0};\nconst size_t ${NAME}_size = sizeof ${NAME} - 1;\n")
file(WRITE ${OUT}.tmp "${body}")
execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different ${OUT}.tmp ${OUT})
