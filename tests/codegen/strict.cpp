// Includes a generated header and has every function in it emitted, so the
// strict-flags test compiles all of it and the disassembly test finds
// evaluate(). HEADER names the header; its namespace is its file's stem.
#include HEADER

#if __cplusplus != 201703L
#error "compile this as C++17"
#endif

#ifndef NS
#define NS segway
#endif

using Scalar = NS::Outputs (*)(const NS::Inputs&) noexcept;
using ArrayOfStructs = void (*)(const NS::Inputs*, NS::Outputs*, std::size_t) noexcept;
using StructOfArrays = void (*)(const NS::InputArrays&, const NS::OutputArrays&, std::size_t) noexcept;

Scalar probe_scalar() { return &NS::evaluate; }
ArrayOfStructs probe_array_of_structs() { return &NS::evaluate; }
StructOfArrays probe_struct_of_arrays() { return &NS::evaluate; }

#ifdef THESIS_TABLES
// evaluate() is constexpr. phi3 far beyond its limit is P alone; the rest at 0 is Z: Table 6, row Z, column P is PS, 12 V.
static_assert(NS::evaluate(NS::Inputs{1, 0, 0, 0, 0}).e_right == 12, "constant evaluation");
#endif
