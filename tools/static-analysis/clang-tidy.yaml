# clang-tidy checks for the code that runs on a module (firmware/, protocol/, hal/): tools/static-analysis/run.
# The groups bugprone, cert, cppcoreguidelines and performance, less the checks that do not fit freestanding,
# fixed-capacity code. Why each one is left out:
#   bugprone-easily-swappable-parameters: adjacent parameters of one type (cycle, node, ...) are the codecs'
#     and the HAL's natural signatures; the types are the wire's.
#   bugprone-exception-escape, cert-err58-cpp: firmware code is built with -fno-exceptions.
#   cppcoreguidelines-avoid-magic-numbers: wire formats, CRCs and fixed-point units are literal constants,
#     named where they matter.
#   cppcoreguidelines-pro-bounds-constant-array-index, -pro-bounds-pointer-arithmetic,
#     -pro-bounds-array-to-pointer-decay: fixed-capacity code indexes std::array with checked indices and
#     passes and walks caller-sized byte buffers (CAN frame data) by pointer and length; there is no gsl::span
#     on the module.
#   cppcoreguidelines-non-private-member-variables-in-classes: message structs are aggregates whose fields are
#     the payload.
#   cppcoreguidelines-avoid-c-arrays: CAN frame data and flash headers are small fixed C arrays by layout.
#   cppcoreguidelines-pro-type-member-init: aggregates are value-initialised where declared ({}).
#   cppcoreguidelines-avoid-non-const-global-variables: the boards' statics are the memory map.
#   cppcoreguidelines-narrowing-conversions, bugprone-narrowing-conversions: -Wconversion -Wsign-conversion
#     -Werror already make every narrowing an explicit cast.
#   cppcoreguidelines-avoid-const-or-ref-data-members: a node holds references to its port, joint and clock
#     by design (no ownership, no heap).
#   cert-dcl16-c, cert-oop54-cpp, cppcoreguidelines-c-copy-assignment-signature: aliases of checks kept
#     under their other names.
# Every finding is an error. A suppression is a NOLINT(check) comment on the line, with its reason beside it.
Checks: >-
  -*,
  bugprone-*,
  cert-*,
  cppcoreguidelines-*,
  performance-*,
  -bugprone-easily-swappable-parameters,
  -bugprone-exception-escape,
  -cert-err58-cpp,
  -cppcoreguidelines-avoid-magic-numbers,
  -cppcoreguidelines-pro-bounds-constant-array-index,
  -cppcoreguidelines-pro-bounds-pointer-arithmetic,
  -cppcoreguidelines-pro-bounds-array-to-pointer-decay,
  -cppcoreguidelines-non-private-member-variables-in-classes,
  -cppcoreguidelines-avoid-c-arrays,
  -cppcoreguidelines-pro-type-member-init,
  -cppcoreguidelines-avoid-non-const-global-variables,
  -cppcoreguidelines-narrowing-conversions,
  -bugprone-narrowing-conversions,
  -cppcoreguidelines-avoid-const-or-ref-data-members,
  -cert-dcl16-c,
  -cert-oop54-cpp,
  -cppcoreguidelines-c-copy-assignment-signature
WarningsAsErrors: '*'
CheckOptions:
  # A class whose copies are deleted (a node, a port: they hold hardware) needs no move members either.
  - key: cppcoreguidelines-special-member-functions.AllowMissingMoveFunctionsWhenCopyIsDeleted
    value: true
HeaderFilterRegex: '/(firmware|protocol|hal)/'
FormatStyle: none
