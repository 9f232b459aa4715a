#include "libevo/deform/deformers.h"

namespace evo {

LatticeDeformer LatticeDeformer::create(QString name, std::vector<LatticeChannel> channels, double startFrame,
                                        double endFrame, int columns, int rows)
{
    LatticeDeformer d;
    d.name = std::move(name);
    d.channels = std::move(channels);
    d.startFrame = startFrame;
    d.endFrame = endFrame;
    d.columns = columns;
    d.rows = rows;
    d.attributes.assign(size_t(std::max(3, d.attributeCount())), 0.0);
    d.attributes[kScale] = 1.0;
    return d;
}

QStringList LatticeDeformer::attributeNames() const
{
    QStringList names{QStringLiteral("scale"), QStringLiteral("offset"), QStringLiteral("shift")};
    for (int i = 1; i + 1 < columns; ++i)
        names << QStringLiteral("t%1").arg(i);
    for (int i = 1; i + 1 < columns; ++i) {
        for (int j = 0; j < rows; ++j)
            names << QStringLiteral("p%1_%2").arg(i).arg(j);
    }
    return names;
}

ScaleOffsetDeformer ScaleOffsetDeformer::create(QString name, std::vector<ScaleOffsetChannel> channels)
{
    ScaleOffsetDeformer d;
    d.name = std::move(name);
    d.channels = std::move(channels);
    d.attributes.assign(size_t(d.attributeCount()), 0.0);
    for (size_t c = 0; c < d.channels.size(); ++c)
        d.attributes[2 * c] = 1.0;
    return d;
}

QStringList ScaleOffsetDeformer::attributeNames() const
{
    QStringList names;
    for (const ScaleOffsetChannel& c : channels)
        names << c.ref.label() + QStringLiteral(".s") << c.ref.label() + QStringLiteral(".o");
    return names;
}

DisplacementDeformer DisplacementDeformer::create(QString name, std::vector<ChannelRef> channels, int harmonics)
{
    DisplacementDeformer d;
    d.name = std::move(name);
    d.channels = std::move(channels);
    d.harmonics = harmonics;
    d.attributes.assign(size_t(d.attributeCount()), 0.0);
    return d;
}

QStringList DisplacementDeformer::attributeNames() const
{
    QStringList names;
    for (const ChannelRef& c : channels) {
        names << c.label() + QStringLiteral(".a0");
        for (int k = 1; k <= harmonics; ++k)
            names << c.label() + QStringLiteral(".a%1").arg(k) << c.label() + QStringLiteral(".b%1").arg(k);
    }
    return names;
}

TempoDeformer TempoDeformer::create(QString name)
{
    TempoDeformer d;
    d.name = std::move(name);
    return d;
}

MirrorDeformer MirrorDeformer::create(QString name)
{
    MirrorDeformer d;
    d.name = std::move(name);
    return d;
}

QString deformerName(const Deformer& d)
{
    return std::visit([](const auto& x) { return x.name; }, d);
}

QString deformerKind(const Deformer& d)
{
    switch (d.index()) {
    case 0: return QStringLiteral("lattice");
    case 1: return QStringLiteral("scaleOffset");
    case 2: return QStringLiteral("displacement");
    case 3: return QStringLiteral("tempo");
    default: return QStringLiteral("mirror");
    }
}

QStringList attributeNames(const Deformer& d)
{
    return std::visit([](const auto& x) { return x.attributeNames(); }, d);
}

const std::vector<double>& attributeValues(const Deformer& d)
{
    return std::visit([](const auto& x) -> const std::vector<double>& { return x.attributes; }, d);
}

std::vector<double>& attributeValues(Deformer& d)
{
    return std::visit([](auto& x) -> std::vector<double>& { return x.attributes; }, d);
}

std::vector<ChannelRef> deformerChannels(const Deformer& d)
{
    struct Visitor {
        std::vector<ChannelRef> operator()(const LatticeDeformer& x) const
        {
            std::vector<ChannelRef> out;
            for (const auto& c : x.channels) out.push_back(c.ref);
            return out;
        }
        std::vector<ChannelRef> operator()(const ScaleOffsetDeformer& x) const
        {
            std::vector<ChannelRef> out;
            for (const auto& c : x.channels) out.push_back(c.ref);
            return out;
        }
        std::vector<ChannelRef> operator()(const DisplacementDeformer& x) const { return x.channels; }
        std::vector<ChannelRef> operator()(const TempoDeformer&) const { return {}; }
        std::vector<ChannelRef> operator()(const MirrorDeformer&) const { return {}; }
    };
    return std::visit(Visitor{}, d);
}

} // namespace evo
