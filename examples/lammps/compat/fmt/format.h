// Lets Debian 12's LAMMPS headers (liblammps-dev 20220106) compile against Debian's fmt 9.
//
// The installed headers include "fmt/format.h" and name fmt::make_args_checked (an fmt 7
// helper), but the package ships no fmt: LAMMPS's own fmt 7.1.3 lives inside liblammps.so as
// fmt::v7_lmp. This file is found first (it is on the include path before the LAMMPS headers),
// includes Debian's fmt 9 header-only and declares the helper, so that the headers parse.
//
// The ABI rule that follows: never call a LAMMPS function template that formats. Those are
// error->all/one/warning/message with a string literal or extra arguments, and utils::logmesg
// with extra arguments. Their instantiations would need symbols taking fmt::v9 types, which
// liblammps.so does not define. Pass a std::string instead (error->all(FLERR, std::string(..))):
// that selects the non-template overload. The ctest lammps.no_fmt_symbols checks the built
// binaries with nm.
#pragma once
#ifndef FMT_HEADER_ONLY
#define FMT_HEADER_ONLY
#endif
#include_next <fmt/format.h>

namespace fmt {
/// The fmt 7 helper named by LAMMPS's templates (declared so that they parse; never called).
template <typename... Args, typename S>
auto make_args_checked(const S&, const remove_reference_t<Args>&... args) {
  return make_format_args(args...);
}
}  // namespace fmt
