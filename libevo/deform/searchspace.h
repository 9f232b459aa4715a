#pragma once

#include "libevo/core/error.h"
#include "libevo/deform/deformers.h"
#include "libevo/motion/motion.h"

#include <memory>
#include <span>
#include <vector>

namespace evo {

class Mirrorer;

// One attribute a gene drives, and how: attribute = its value in the search space +
// (gene value − gene default) × factor (factor finite and ≠ 0).
struct GeneLink {
    int deformer = 0;
    QString attribute;
    double factor = 1.0;
    bool operator==(const GeneLink&) const = default;
};

// One gene: binds one attribute of one deformer (by index in the search space and by the
// attribute's name) to a value in [minimum, maximum], and optionally further attributes
// (`links`: the mirrored joint of a symmetric gene, the other joints of a limb's step timing).
// The gene's value is in `unit` — "°" (degrees), "frames", "%", "on/off" (a switch: on from 0.5,
// the mirror gene) or empty for the attribute's own
// units (box heights, time in frames, scale factors) — and reaches each attribute through its
// factor: attribute = its value in the space + (value − defaultValue) × factor, so the
// all-defaults genome reproduces what the meta-designer built (the input itself when the
// deformers are at their identity). With factor 1 (every project saved before units) the
// gene's value is the attribute's value itself and `defaultValue` equals it.
// Example: a lattice's "offset" in box heights driven in degrees has factor 1 / (box height);
// a point offset "p<i>_<j>" has 1 / (box height × the point's peak Bernstein weight), so a gene
// of 10° moves the curve by 10° where the point pulls hardest.
struct Gene {
    QString name;
    int deformer = 0;
    QString attribute;
    double minimum = 0.0;
    double maximum = 1.0;
    double defaultValue = 0.0;
    QString unit;
    double factor = 1.0;
    std::vector<GeneLink> links;

    // The primary binding (deformer, attribute, factor) followed by the links.
    std::vector<GeneLink> bindings() const;
    // The value of a bound attribute whose value in the space is `base`, for gene value `value`
    // through `factor` (the formula above; exactly `base` at the default, and exactly `value`
    // when factor is 1 and base equals the default).
    double attributeValue(double base, double factor, double value) const;
    bool operator==(const Gene&) const = default;
};

// A genome: one value per gene, in the search space's gene order.
using Genome = std::vector<double>;

// The meta-designer's search space: deformers applied in order, and the genes bound to them.
struct SearchSpace {
    std::vector<Deformer> deformers;
    std::vector<Gene> genes;

    Genome defaultGenome() const;
    // The gene bound to this deformer attribute (by its primary binding or a link), or -1.
    int findGene(int deformer, const QString& attribute) const;
    // The deformer's attribute values with the genome's genes applied (what Phenotyper uses);
    // genes past the genome's end keep their defaults.
    std::vector<double> effectiveAttributes(int deformer, std::span<const double> genome) const;
    // Moves a gene's default to `value` and every attribute it drives with it, so the space
    // with the new default deforms as the old one did at that value.
    void setGeneDefault(int gene, double value);
    bool operator==(const SearchSpace&) const = default;
};

// Checks the space against the clip it deforms: channels exist, windows and grids are sane,
// every gene binding names an existing attribute (at most one binding per attribute), factors
// are finite and not 0, minimum < maximum, the default lies in range and (factor 1) equals the
// attribute's value, a tempo stays above 0 over the gene's range. The error names the
// deformer or gene.
Status validateSearchSpace(const SearchSpace& space, const Clip& input);

// Checks a genome for a space: its length, and every value finite and within its gene's range.
// The error names the gene.
Status validateGenome(const SearchSpace& space, std::span<const double> genome);

// The search space bound to one input clip, ready to turn genomes into motions quickly:
// channel names are resolved and the input's rotation channels unwrapped once. Immutable
// after prepare(); apply() is const and safe to call from many threads at once.
class Phenotyper {
public:
    // Empty (no space, no input), to be assigned from prepare(), which makes usable ones.
    Phenotyper() = default;
    static Result<Phenotyper> prepare(SearchSpace space, Clip input);

    // phenotype = apply(space, genome, input): the input's motion deformed by every deformer
    // in order, with the genome's values on the attributes its genes bind. The input is never
    // modified; the result has the input's frame count and channel layout, and channels no
    // deformer touches are copied bit for bit. Its frame time is the input's divided by the
    // tempo deformers' tempos (the input's own when there are none or they are at 1).
    Result<Motion> apply(std::span<const double> genome) const;
    // apply() without validating the genome (the caller has).
    Motion applyValid(std::span<const double> genome) const;
    // applyValid() into `out`, reusing its storage (no allocation when it already has the
    // input's shape): for loops that make many phenotypes.
    void applyInto(std::span<const double> genome, Motion& out) const;

    // Whether the genome's phenotype is mirrored (an odd number of mirror deformers on).
    bool mirrored(std::span<const double> genome) const;
    bool canMirror() const { return mMirror != nullptr; }
    const SearchSpace& space() const { return mSpace; }
    const Clip& input() const { return mInput; }

private:
    struct Bound {
        std::vector<int> channels;    // frame channel index per deformer channel
        std::vector<int> geneOf;      // per attribute: the gene index, or -1
        std::vector<double> factorOf; // per attribute: the factor of the gene's binding
        std::vector<bool> masked;     // displacement: per channel, its joint is switched off
        std::vector<int> pinChannels; // displacement: frame channel index per pin
        std::vector<double> pinValues; // displacement: each pin's value, unwrapped like the channel
        std::vector<double> identity; // attribute values that change nothing
    };

    SearchSpace mSpace;
    Clip mInput;
    std::vector<Bound> mBound;
    Motion mUnwrapped;             // the input with rotation channels made continuous
    std::vector<int> mDeformable;  // every channel some deformer may write, ascending
    std::shared_ptr<const Mirrorer> mMirror; // when the space has a mirror deformer
};

// Convenience: prepare and apply once.
Result<Motion> applySearchSpace(const SearchSpace& space, std::span<const double> genome, const Clip& input);

} // namespace evo
