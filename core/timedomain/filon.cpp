#include "timedomain/filon.h"

#include <cmath>
#include <cstddef>

namespace davit {

void addFilonWeights(const std::vector<double>& x, double s, bool cosine, std::vector<double>& w)
{
    for (std::size_t k = 0; k + 1 < x.size(); ++k) {
        const double a = x[k], b = x[k + 1], h = b - a;
        if (std::abs(s) * h < 1e-4) {
            // Trapezoid on a piece far shorter than the period.
            const double ca = cosine ? std::cos(s * a) : std::sin(s * a);
            const double cb = cosine ? std::cos(s * b) : std::sin(s * b);
            w[k] += 0.5 * h * ca;
            w[k + 1] += 0.5 * h * cb;
            continue;
        }
        const double sa = std::sin(s * a), sb = std::sin(s * b);
        const double ca = std::cos(s * a), cb = std::cos(s * b);
        const double mid = 0.5 * s * (a + b), half = std::sin(0.5 * s * h);
        const double s2h = s * s * h;
        if (cosine) {
            // (fb sb − fa sa)/s + (fb − fa)(−2 sin(mid) half)/(s² h)
            const double d = -2.0 * std::sin(mid) * half / s2h;
            w[k] += -sa / s - d;
            w[k + 1] += sb / s + d;
        } else {
            // (fa ca − fb cb)/s + (fb − fa)(2 cos(mid) half)/(s² h)
            const double d = 2.0 * std::cos(mid) * half / s2h;
            w[k] += ca / s - d;
            w[k + 1] += -cb / s + d;
        }
    }
}

} // namespace davit
