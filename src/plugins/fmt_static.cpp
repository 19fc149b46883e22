// fmt's compiled part, for the statically linked command only (CMakeLists.txt). The
// library and every other target link Debian's libfmt.so; a static link cannot take a
// shared library, and Debian's libfmt-dev ships no libfmt.a. Its fmt/format-inl.h, read
// here without FMT_HEADER_ONLY, defines fmt's out-of-line functions in this one unit;
// the templates that fmt/format.h declares `extern template` are instantiated below.

#include <fmt/format-inl.h>

FMT_BEGIN_NAMESPACE
namespace detail {
template FMT_API auto thousands_sep_impl(locale_ref) -> thousands_sep_result<char>;
template FMT_API auto decimal_point_impl(locale_ref) -> char;
template FMT_API auto dragonbox::to_decimal(float x) noexcept -> dragonbox::decimal_fp<float>;
template FMT_API auto dragonbox::to_decimal(double x) noexcept -> dragonbox::decimal_fp<double>;
}  // namespace detail
FMT_END_NAMESPACE
