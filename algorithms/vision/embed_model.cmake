# Writes OUT, a C++ source holding the bytes of MODEL as wb::vision::kShippedWeldModel
# (the shipped ONNX network; readNetFromONNX reads it from memory, so the
# program needs no model file at run time).
file(READ "${MODEL}" hex HEX)
string(LENGTH "${hex}" n)
math(EXPR bytes "${n} / 2")
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "'\\\\x\\1'," body "${hex}")
string(REGEX REPLACE "(('\\\\x[0-9a-f][0-9a-f]',){32})" "\\1\n" body "${body}")
file(WRITE "${OUT}" "// Generated from ${MODEL} by embed_model.cmake; do not edit.\n#include <cstddef>\nnamespace wb::vision {\nextern const char kShippedWeldModel[];\nextern const std::size_t kShippedWeldModelSize;\nconst char kShippedWeldModel[] = {\n${body}\n};\nconst std::size_t kShippedWeldModelSize = ${bytes};\n}  // namespace wb::vision\n")
