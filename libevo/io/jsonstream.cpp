#include "libevo/io/jsonstream.h"

#include <QIODevice>
#include <QJsonArray>
#include <QJsonDocument>

namespace evo {

namespace {

// Qt indents four spaces a level; the top-level array's elements sit two levels in.
constexpr qsizetype kIndent = 4;
const QByteArray kElementIndent(2 * kIndent, ' ');

} // namespace

JsonArrayWriter::JsonArrayWriter(QIODevice& out, QJsonObject head, const QString& key, const QString& fileName)
    : mOut(out), mFileName(fileName)
{
    head[key] = QJsonArray();
    const QByteArray text = QJsonDocument(head).toJson(QJsonDocument::Indented);
    // An empty array at level one is `"key": [\n    ]`. A raw newline and four spaces before a
    // quote only start a top-level member (strings escape their newlines), so this is the one.
    const QByteArray open = "\n" + QByteArray(kIndent, ' ') + '"' + key.toUtf8() + "\": [\n";
    const qsizetype at = text.indexOf(open + QByteArray(kIndent, ' ') + ']');
    Q_ASSERT(at >= 0);
    mBefore = text.left(at + open.size());
    mAfter = text.mid(at + open.size());
}

QByteArray JsonArrayWriter::elementText(const QJsonObject& element)
{
    const QByteArray alone = QJsonDocument(element).toJson(QJsonDocument::Indented); // "{\n…}\n"
    QByteArray text;
    text.reserve(alone.size() + alone.count('\n') * kElementIndent.size());
    text += kElementIndent;
    for (qsizetype i = 0, end = alone.size() - 1; i < end; ++i) { // without the final newline
        text += alone[i];
        if (alone[i] == '\n')
            text += kElementIndent;
    }
    return text;
}

Status JsonArrayWriter::write(const QByteArray& bytes)
{
    if (mOut.write(bytes) != bytes.size())
        return Error{mFileName, 0, QStringLiteral("cannot save: %1").arg(mOut.errorString())};
    return Ok{};
}

Status JsonArrayWriter::begin()
{
    return write(mBefore);
}

Status JsonArrayWriter::append(const QJsonObject& element)
{
    QByteArray text = elementText(element);
    if (mElements++ > 0)
        text.prepend(",\n");
    return write(text);
}

Status JsonArrayWriter::finish()
{
    return write(mElements > 0 ? "\n" + mAfter : mAfter);
}

Result<QByteArray> readJsonArray(QIODevice& in, const QByteArray& key, const QString& fileName,
                                 const std::function<Status(const QByteArray&)>& element)
{
    QByteArray head, current, topString;
    int depth = 0;        // containers open, outside the array's elements
    int elementDepth = 0; // within an element
    bool inString = false, escaped = false;
    bool keyRead = false;  // the last top-level token was a string equal to `key`
    bool keyFound = false; // `key` and its colon: the next value may be the array
    bool inArray = false, inElement = false;
    bool afterElement = false, afterComma = false;
    qint64 offset = 0;
    auto bad = [&](const QString& what) { return Error{fileName, 0, QStringLiteral("%1 at byte %2").arg(what).arg(offset)}; };

    QByteArray chunk;
    while (!(chunk = in.read(1 << 16)).isEmpty()) {
        for (const char c : std::as_const(chunk)) {
            ++offset;
            if (inElement) {
                if (element)
                    current += c;
                if (inString) {
                    if (escaped)
                        escaped = false;
                    else if (c == '\\')
                        escaped = true;
                    else if (c == '"')
                        inString = false;
                } else if (c == '"') {
                    inString = true;
                } else if (c == '{' || c == '[') {
                    ++elementDepth;
                } else if ((c == '}' || c == ']') && --elementDepth == 0) {
                    if (Status s = element ? element(current) : Status(Ok{}); !s)
                        return s.error();
                    current.clear();
                    inElement = false;
                    afterElement = true;
                }
                continue;
            }
            if (inArray) { // between elements
                if (c == ' ' || c == '\n' || c == '\r' || c == '\t')
                    continue;
                if (c == ',' && afterElement) {
                    afterElement = false;
                    afterComma = true;
                } else if (c == ']' && !afterComma) {
                    head += c;
                    --depth;
                    inArray = false;
                } else if ((c == '{' || c == '[') && !afterElement) {
                    current = QByteArray(1, c);
                    elementDepth = 1;
                    inElement = true;
                    afterComma = false;
                } else {
                    return bad(afterElement ? QStringLiteral("a comma or ] expected after an element of \"%1\"").arg(QString::fromUtf8(key))
                                            : QStringLiteral("an object expected in \"%1\"").arg(QString::fromUtf8(key)));
                }
                continue;
            }
            head += c;
            if (inString) {
                if (escaped) {
                    escaped = false;
                } else if (c == '\\') {
                    escaped = true;
                } else if (c == '"') {
                    inString = false;
                    keyRead = depth == 1 && topString == key;
                    continue;
                }
                if (depth == 1 && topString.size() <= key.size())
                    topString += c;
                continue;
            }
            switch (c) {
            case ' ':
            case '\n':
            case '\r':
            case '\t': continue;
            case '"':
                inString = true;
                topString.clear();
                keyFound = false;
                continue;
            case ':':
                keyFound = keyRead;
                keyRead = false;
                continue;
            case '[':
                inArray = keyFound && depth == 1;
                afterElement = afterComma = false;
                ++depth;
                break;
            case '{': ++depth; break;
            case '}':
            case ']': --depth; break;
            default: break;
            }
            keyRead = keyFound = false;
        }
    }
    if (inString || inElement || inArray || depth != 0)
        return bad(QStringLiteral("the text ends early"));
    return head;
}

} // namespace evo
