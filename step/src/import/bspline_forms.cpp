#include "bspline_forms.hpp"

namespace brepscope::step::import_detail {

std::vector<double> implied_knots(std::string_view form, int degree, std::size_t poles) {
    const auto n = static_cast<long>(poles) - 1;
    std::vector<double> k;
    if (form == "BEZIER") {
        k.assign(static_cast<std::size_t>(degree + 1), 0.0);
        k.insert(k.end(), static_cast<std::size_t>(degree + 1), 1.0);
    } else if (form == "UNIFORM") {
        for (long i = -degree; i <= n + 1; ++i)
            k.push_back(static_cast<double>(i));
    } else {  // QUASI_UNIFORM
        k.assign(static_cast<std::size_t>(degree + 1), 0.0);
        for (long i = 1; i <= n - degree; ++i)
            k.push_back(static_cast<double>(i));
        k.insert(k.end(), static_cast<std::size_t>(degree + 1),
                 static_cast<double>(n - degree + 1));
    }
    return k;
}

std::string_view bspline_form(const Entity& e, std::string_view simple_knots,
                              std::string_view bezier, std::string_view uniform,
                              std::string_view quasi) {
    auto is = [&](std::string_view type) {
        return e.is_complex() ? e.find_partial(type).has_value() : e.type() == type;
    };
    if (is(simple_knots))
        return "KNOTS";
    if (is(bezier))
        return "BEZIER";
    if (is(uniform))
        return "UNIFORM";
    if (is(quasi))
        return "QUASI_UNIFORM";
    return {};
}

}  // namespace brepscope::step::import_detail
