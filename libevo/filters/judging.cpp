#include "libevo/filters/judging.h"

#include <algorithm>

namespace evo {

double centimetresPerUnit(const Skeleton& skeleton)
{
    return kAssumedBodyHeightCm / bodyHeight(skeleton); // bodyHeight() is never below 1e-9
}

double quantile(std::vector<double>& values, double p)
{
    if (values.empty())
        return 0.0;
    const auto at = values.begin() + std::ptrdiff_t(std::clamp(p, 0.0, 1.0) * double(values.size() - 1));
    std::nth_element(values.begin(), at, values.end());
    return *at;
}

double scoreOf(std::vector<double> perFrame)
{
    if (perFrame.empty())
        return 0.0;
    const double at = kScoreQuantile * double(perFrame.size() - 1);
    const size_t below = size_t(at);
    std::nth_element(perFrame.begin(), perFrame.begin() + std::ptrdiff_t(below), perFrame.end());
    const double low = perFrame[below];
    if (below + 1 >= perFrame.size())
        return low;
    const double high = *std::min_element(perFrame.begin() + std::ptrdiff_t(below + 1), perFrame.end());
    return low + (at - double(below)) * (high - low);
}

std::vector<FrameTerm> worstFrames(const std::vector<double>& perFrame, int count)
{
    std::vector<FrameTerm> terms;
    for (size_t f = 0; f < perFrame.size(); ++f)
        if (perFrame[f] > 0.0)
            terms.push_back({int(f), perFrame[f]});
    const size_t keep = std::min(terms.size(), size_t(std::max(count, 0)));
    std::partial_sort(terms.begin(), terms.begin() + std::ptrdiff_t(keep), terms.end(), [](const FrameTerm& a, const FrameTerm& b) {
        return a.value > b.value || (a.value == b.value && a.frame < b.frame);
    });
    terms.resize(keep);
    return terms;
}

int worstFrame(const std::vector<double>& perFrame)
{
    int worst = -1;
    for (size_t f = 0; f < perFrame.size(); ++f)
        if (perFrame[f] > 0.0 && (worst < 0 || perFrame[f] > perFrame[size_t(worst)]))
            worst = int(f);
    return worst;
}

} // namespace evo
