#include "timedomain/filon.h"

#include <cmath>
#include <cstddef>

namespace davit {

void addFilonWeights(const std::vector<double>& x, double s, bool cosine, std::vector<double>& w)
{
    for (std::size_t k = 0; k + 1 < x.size(); ++k) {
        const double h = x[k + 1] - x[k], m = 0.5 * (x[k] + x[k + 1]);
        const double q = 0.5 * s * h, q2 = q * q;
        // C0 = ∫cos(su) du = h sin(q)/q,  S1 = ∫u sin(su) du = (h²/2q²)(sin q − q cos q), over
        // |u| <= h/2; series where the closed forms would cancel.
        const double c0 = std::abs(q) < 1e-4 ? h * (1.0 - q2 / 6.0) : h * std::sin(q) / q;
        const double s1 = std::abs(q) < 0.1
                              ? 0.5 * h * h * q * (1.0 / 3.0 - q2 / 30.0 + q2 * q2 / 840.0)
                              : 0.5 * h * h * (std::sin(q) - q * std::cos(q)) / q2;
        const double sm = std::sin(s * m), cm = std::cos(s * m);
        if (cosine) {
            w[k] += 0.5 * cm * c0 + sm * s1 / h;
            w[k + 1] += 0.5 * cm * c0 - sm * s1 / h;
        } else {
            w[k] += 0.5 * sm * c0 - cm * s1 / h;
            w[k + 1] += 0.5 * sm * c0 + cm * s1 / h;
        }
    }
}

} // namespace davit
