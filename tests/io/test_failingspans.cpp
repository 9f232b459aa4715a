// The frames a timeline marks (failingSpans): none for an input judged against itself, and for
// a child whose root slides 60 cm/s sideways over frames [a, b] the foot-skate marks lie inside
// that window — on every shared clip where foot skate applies.

#include "libevo/filters/judging.h"
#include "libevo/io/filterreport.h"
#include "libevo/motion/bodyparts.h"
#include "tests/support/testdata.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

using namespace evo;

namespace {

class FailingSpans : public ::testing::TestWithParam<test::ClipInput> {};

FilterSettings everyFilter(const Clip& clip)
{
    FilterSettings f = FilterSettings::defaults(clip);
    f.balance.enabled = f.collision.enabled = f.skate.enabled = true;
    return f;
}

} // namespace

TEST_P(FailingSpans, NoneForTheInputAndTheSlideWindowForASlidingRoot)
{
    const Clip input = test::loadInput(GetParam());
    ASSERT_GT(input.motion.frameCount(), 10);
    const FilterSettings settings = everyFilter(input);
    auto self = filterReport(input, settings, &input);
    ASSERT_TRUE(self.ok()) << qPrintable(self.error().toString());
    EXPECT_TRUE(failingSpans(self.value(), input.motion.frameTime()).empty());

    // The root slides along a horizontal axis at 60 cm/s from frame a to b, then keeps the
    // offset. The root's position channels are world axes (it has no parent).
    const BodyFrame body = bodyFrame(input);
    const int side = body.upAxis == 0 ? 1 : 0;
    int channel = -1;
    const std::vector<Channel>& rootChannels = input.skeleton.joint(0).channels;
    for (size_t k = 0; k < rootChannels.size(); ++k)
        if (isPosition(rootChannels[k]) && channelAxis(rootChannels[k]) == side)
            channel = input.skeleton.firstChannel(0) + int(k);
    if (channel < 0)
        GTEST_SKIP() << "the root has no position channel to slide";
    const int frames = input.motion.frameCount();
    const int a = frames / 4, b = 3 * frames / 4;
    const double perFrame = 60.0 / centimetresPerUnit(body) * input.motion.frameTime(); // file units a frame
    Clip sliding = input;
    for (int f = 0; f < frames; ++f)
        sliding.motion.setValue(f, channel, input.motion.value(f, channel) + perFrame * (std::clamp(f, a, b) - a));

    auto report = filterReport(sliding, settings, &input);
    ASSERT_TRUE(report.ok()) << qPrintable(report.error().toString());
    const std::vector<FailingSpan> spans = failingSpans(report.value(), input.motion.frameTime());
    if (!report->judgement.applicable.skate)
        GTEST_SKIP() << "foot skate does not apply: " << qPrintable(report->judgement.applicable.skateNote);
    // Velocities and contacts are estimated over a few frames either side (0.05 s of slack).
    const int slack = std::max(2, int(std::lround(0.05 / input.motion.frameTime())));
    int skateFrames = 0;
    for (const FailingSpan& s : spans) {
        ASSERT_LE(s.first, s.last);
        if (s.filter != FilterId::Skate)
            continue;
        skateFrames += s.last - s.first + 1;
        // A foot slides only while the root does.
        EXPECT_GE(s.first, a - slack) << s.first << "–" << s.last;
        EXPECT_LE(s.last, b + slack) << s.first << "–" << s.last;
    }
    // A foot is planted for much of a window of a second or more: a good part of it is marked.
    std::printf("[ %s ] skate marks %d of %d sliding frames\n", GetParam().label, skateFrames, b - a);
    if ((b - a) * input.motion.frameTime() >= 1.0)
        EXPECT_GT(skateFrames, (b - a) / 4);

    // The spans are exactly the frames over the tolerance, in order and without overlap.
    const std::vector<double>& slide = report->judgement.skate.addedSlide;
    std::vector<bool> marked(slide.size(), false);
    for (const FailingSpan& s : spans)
        if (s.filter == FilterId::Skate)
            for (int f = s.first; f <= s.last; ++f) {
                EXPECT_FALSE(marked[size_t(f)]);
                marked[size_t(f)] = true;
            }
    for (size_t f = 0; f < slide.size(); ++f)
        EXPECT_EQ(marked[f], slide[f] / input.motion.frameTime() > settings.skate.tolerance) << "frame " << f;
}

INSTANTIATE_TEST_SUITE_P(SharedMotions, FailingSpans, ::testing::ValuesIn(test::sharedClipInputs()), test::labelName<test::ClipInput>);
