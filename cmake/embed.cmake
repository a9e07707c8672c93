# Writes the text of IN into OUT as a C++ raw string literal named NAME (namespace symdyn).
file(READ "${IN}" content)
file(WRITE "${OUT}.tmp" "// Generated from ${IN} at build time. Do not edit.\n#include <string>\nnamespace symdyn {\nextern const char* const ${NAME};\nconst char* const ${NAME} = R\"symdyn_template(${content})symdyn_template\";\n}  // namespace symdyn\n")
file(COPY_FILE "${OUT}.tmp" "${OUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUT}.tmp")
