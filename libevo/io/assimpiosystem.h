#pragma once

#include <assimp/IOSystem.hpp>

#include <QByteArray>
#include <QDir>
#include <QString>

namespace evo {

// Lets Assimp read the main file from bytes we already hold (the QIODevice the caller gave
// us) and any file it references (glTF buffers, textures) from the main file's folder.
// Read-only: opening for writing fails. Only regular files open: a reference to a device, a
// pipe or a folder does not exist for Assimp.
class AssimpIoSystem final : public Assimp::IOSystem {
public:
    AssimpIoSystem(QByteArray mainBytes, const QString& mainPath);

    // The name to pass to Assimp::Importer::ReadFile for the main file.
    std::string mainName() const { return mMainName; }

    bool Exists(const char* file) const override;
    char getOsSeparator() const override { return '/'; }
    Assimp::IOStream* Open(const char* file, const char* mode) override;
    void Close(Assimp::IOStream* stream) override;

private:
    QString resolve(const char* file) const;

    QByteArray mMain;
    std::string mMainName;
    QDir mFolder;
};

} // namespace evo
