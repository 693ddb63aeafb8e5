#pragma once

// UVMS_NODISCARD marks a status or result enumeration [[nodiscard]], so that
// every function returning it by value must have its result read
// (-Werror=unused-result in tools/cmake/UvmsTargets.cmake):
//
//   enum class UVMS_NODISCARD SolveStatus { kOk, ... };
//
// It is [[nodiscard]] itself; the macro exists only because clang-format 14
// (the project's formatter) mangles the layout of an enumeration whose
// attribute is spelled out between `enum class` and its name, and leaves
// this spelling alone.

#define UVMS_NODISCARD [[nodiscard]]
