#pragma once

// JSON documents too large to hold: an object whose one big array (amplify's "variants") is
// written or read an element at a time, with memory bounded by one element, not the array.

#include "libevo/core/error.h"

#include <QByteArray>
#include <QJsonObject>
#include <QString>

#include <functional>

class QIODevice;

namespace evo {

// Writes, piece by piece, exactly the bytes of QJsonDocument(object).toJson(Indented), where
// `object` is `head` with `key` set to the array of the appended elements, in order. Qt's
// indented form puts an object's members in key order, four spaces a level; the text around
// the array is Qt's own (head serialized with an empty array, cut at the array), and each
// element is Qt's serialization of it alone, moved two levels in. `key` must be a top-level key
// that needs no escaping (ASCII letters). Errors name `fileName` and the device's error.
class JsonArrayWriter {
public:
    JsonArrayWriter(QIODevice& out, QJsonObject head, const QString& key, const QString& fileName);

    // Writes what comes before the first element: once, before append() or finish().
    Status begin();
    Status append(const QJsonObject& element);
    // Writes the end of the array and the rest of the object.
    Status finish();

    // The text of `element` as an element of the top-level array (without its separator).
    static QByteArray elementText(const QJsonObject& element);

private:
    Status write(const QByteArray& bytes);

    QIODevice& mOut;
    QString mFileName;
    QByteArray mBefore, mAfter; // the document up to the array's first element, from after its last
    qint64 mElements = 0;
};

// Reads a JSON object from `in` a chunk at a time. Each element of its top-level array `key`
// (found by the key as written, unescaped) goes to `element` as its bytes, in order, and is then
// dropped; the object's other bytes, with that array left empty ("key": []), are returned (to be
// parsed with QJsonDocument, which checks them). The elements must be objects or arrays,
// separated by single commas; each is checked as a bracket-balanced text only (parsing it is the
// caller's; with no `element`, they are only checked). Errors (`element`'s, or the text's: it ends inside a string or a container, or an
// element is not an object, or commas are missing or doubled) stop the reading; they name
// `fileName` and the byte offset.
Result<QByteArray> readJsonArray(QIODevice& in, const QByteArray& key, const QString& fileName,
                                 const std::function<Status(const QByteArray&)>& element);

} // namespace evo
