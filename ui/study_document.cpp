#include "study_document.h"

#include "base/atomic_file.h"
#include "base/error.h"
#include "base/log.h"
#include "base/paths.h"
#include "base/units.h"
#include "mesh/mesh_io.h"
#include "mesh/mesh_ops.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QUndoCommand>

namespace fs = std::filesystem;

namespace davit::ui {

namespace {

constexpr const char* kHullsKey = "imported_hulls";

using VesselMap = std::map<std::string, Vessel>;

std::string key(const fs::path& p)
{
    return fs::absolute(p).lexically_normal().string();
}

/// One edit: the study and the edited vessel definitions before and after (small; exact
/// restore on undo).
class StudyEditCommand final : public QUndoCommand {
public:
    StudyEditCommand(StudyDocument* doc, Study before, Study after, VesselMap vBefore,
                     VesselMap vAfter, const QString& text, const QString& field)
        : QUndoCommand(text), m_doc(doc), m_before(std::move(before)), m_after(std::move(after)),
          m_vBefore(std::move(vBefore)), m_vAfter(std::move(vAfter)), m_field(field)
    {
    }
    void undo() override { m_doc->setStateInternal(m_before, m_vBefore); }
    void redo() override { m_doc->setStateInternal(m_after, m_vAfter); }
    int id() const override { return 1; }
    bool mergeWith(const QUndoCommand* other) override
    {
        const auto* o = static_cast<const StudyEditCommand*>(other);
        if (o->m_field != m_field || m_field.isEmpty())
            return false;
        m_after = o->m_after;
        m_vAfter = o->m_vAfter;
        return true;
    }

private:
    StudyDocument* m_doc;
    Study m_before, m_after;
    VesselMap m_vBefore, m_vAfter;
    QString m_field;
};

class ImportHullCommand final : public QUndoCommand {
public:
    ImportHullCommand(StudyDocument* doc, ImportedHull hull)
        : QUndoCommand(QObject::tr("Import hull %1").arg(hull.name)), m_doc(doc),
          m_hull(std::move(hull))
    {
    }
    void redo() override
    {
        auto v = m_doc->importedHulls();
        v.push_back(m_hull);
        m_doc->setImportedInternal(std::move(v));
    }
    void undo() override
    {
        auto v = m_doc->importedHulls();
        if (!v.empty())
            v.pop_back();
        m_doc->setImportedInternal(std::move(v));
    }

private:
    StudyDocument* m_doc;
    ImportedHull m_hull;
};

bool isBundled(const fs::path& p)
{
    try {
        std::error_code ec;
        const fs::path res = fs::weakly_canonical(resourceDir(), ec);
        const fs::path abs = fs::weakly_canonical(fs::absolute(p), ec);
        const fs::path rel = abs.lexically_relative(res);
        return !rel.empty() && *rel.begin() != "..";
    } catch (const std::exception&) {
        return false; // no resources folder: nothing is bundled
    }
}

/// `p` relative to `dir` when possible (generic separators), else absolute.
std::string relativeTo(const fs::path& p, const fs::path& dir)
{
    std::error_code ec;
    const fs::path rel = fs::relative(p, dir, ec);
    return ec || rel.empty() ? fs::absolute(p).generic_string() : rel.generic_string();
}

/// A file-system-friendly version of a hull name.
QString safeName(const QString& name)
{
    QString s;
    for (QChar c : name)
        s += c.isLetterOrNumber() || c == QLatin1Char('-') || c == QLatin1Char('_')
                 ? c
                 : QLatin1Char('_');
    return s.isEmpty() ? QStringLiteral("hull") : s;
}

} // namespace

PanelMesh transformedMesh(PanelMesh m, double scale, const Eigen::Vector3d& offset,
                          const Eigen::Vector3d& rotationDeg)
{
    if (m.nPanels() == 0)
        return m;
    m.scale(scale);
    m.transform(rotationXYZ(degToRad(rotationDeg.x()), degToRad(rotationDeg.y()),
                            degToRad(rotationDeg.z())),
                offset);
    return m;
}

StudyDocument::StudyDocument(QObject* parent) : QObject(parent) {}

StudyDocument::~StudyDocument() = default;

void StudyDocument::open(const QString& path)
{
    Study s = readStudy(path.toStdString()); // throws; nothing changed yet
    std::vector<ImportedHull> hulls = readImportedHulls(path);
    reset(s, path);
    if (!hulls.empty()) {
        m_imported = std::move(hulls);
        emit changed();
    }
}

void StudyDocument::reset(const Study& study, const QString& path)
{
    m_study = study;
    m_hasStudy = true;
    m_path = path;
    m_imported.clear();
    m_vessels.clear();
    m_undo.clear();
    m_undo.setClean();
    emit fileChanged(m_path);
    emit changed();
}

std::vector<ImportedHull> StudyDocument::readImportedHulls(const QString& studyPath) const
{
    std::vector<ImportedHull> out;
    QFile f(studyPath);
    if (!f.open(QIODevice::ReadOnly))
        return out;
    const QJsonDocument doc = QJsonDocument::fromJson(f.readAll());
    const QJsonArray list = doc.object().value(QLatin1String(kHullsKey)).toArray();
    const QDir dir = QFileInfo(studyPath).absoluteDir();
    for (int i = 0; i < list.size(); ++i) {
        const QJsonObject o = list.at(i).toObject();
        ImportedHull h;
        h.name = o.value(QStringLiteral("name")).toString();
        const QString file = o.value(QStringLiteral("file")).toString();
        if (file.isEmpty()) {
            logWarning(QStringLiteral("%1: %2[%3] has no \"file\": skipped")
                           .arg(studyPath, QLatin1String(kHullsKey))
                           .arg(i)
                           .toStdString());
            continue;
        }
        h.sourceFile = QDir::cleanPath(dir.absoluteFilePath(file));
        if (h.name.isEmpty())
            h.name = QFileInfo(h.sourceFile).completeBaseName();
        h.scale = o.value(QStringLiteral("scale")).toDouble(1.0);
        const QJsonArray off = o.value(QStringLiteral("offset_m")).toArray();
        const QJsonArray rot = o.value(QStringLiteral("rotation_deg")).toArray();
        for (int k = 0; k < 3; ++k) {
            h.offset[k] = off.size() == 3 ? off.at(k).toDouble() : 0.0;
            h.rotationDeg[k] = rot.size() == 3 ? rot.at(k).toDouble() : 0.0;
        }
        h.generator = o.value(QStringLiteral("generator")).toString();
        try {
            PanelMesh m = readMesh(h.sourceFile.toStdString());
            m.name = h.name.toStdString();
            h.raw = m;
            h.mesh = transformedMesh(std::move(m), h.scale, h.offset, h.rotationDeg);
        } catch (const std::exception& e) {
            logError(QStringLiteral("imported hull %1 not loaded: %2")
                         .arg(h.name, QString::fromUtf8(e.what()))
                         .toStdString());
        }
        out.push_back(std::move(h));
    }
    return out;
}

void StudyDocument::writeStudyWithHulls(const Study& s, const fs::path& target,
                                        const std::vector<ImportedHull>& hulls) const
{
    if (hulls.empty()) {
        writeStudy(s, target); // core writer: validates, relative paths, atomic
        return;
    }
    s.validate();
    const fs::path abs = fs::absolute(target);
    const fs::path dir = abs.parent_path();
    std::string text = studyToJson(s, dir);
    // Splice the extra key in before the closing brace of core's text (its layout is kept).
    const std::size_t close = text.find_last_of('}');
    DAVIT_REQUIRE(close != std::string::npos, "the study JSON has no closing brace", "", "",
                  "report this as a bug");
    std::size_t end = close;
    while (end > 0 && (text[end - 1] == '\n' || text[end - 1] == ' '))
        --end;
    std::string entries = ",\n  \"" + std::string(kHullsKey) + "\": [";
    for (std::size_t i = 0; i < hulls.size(); ++i) {
        const ImportedHull& h = hulls[i];
        QJsonObject o;
        o.insert(QStringLiteral("name"), h.name);
        o.insert(QStringLiteral("file"),
                 QString::fromStdString(relativeTo(h.sourceFile.toStdString(), dir)));
        o.insert(QStringLiteral("scale"), h.scale);
        o.insert(QStringLiteral("offset_m"), QJsonArray{h.offset.x(), h.offset.y(), h.offset.z()});
        o.insert(QStringLiteral("rotation_deg"),
                 QJsonArray{h.rotationDeg.x(), h.rotationDeg.y(), h.rotationDeg.z()});
        if (!h.generator.isEmpty())
            o.insert(QStringLiteral("generator"), h.generator);
        entries += (i ? ",\n    " : "\n    ") +
                   QJsonDocument(o).toJson(QJsonDocument::Compact).toStdString();
    }
    entries += "\n  ]\n}\n";
    text = text.substr(0, end) + entries;
    QJsonParseError err{};
    QJsonDocument::fromJson(QByteArray::fromStdString(text), &err);
    DAVIT_REQUIRE(err.error == QJsonParseError::NoError, "the study JSON with hulls is not valid",
                  err.errorString().toStdString(), "", "report this as a bug");
    AtomicFile out(abs);
    out.write(text);
    out.commit();
}

bool StudyDocument::differsFromFile(const fs::path& path, const Vessel& v) const
{
    try {
        return vesselToJson(readVessel(path)) != vesselToJson(v);
    } catch (const std::exception&) {
        return true; // missing or unreadable: writing it is what makes it right
    }
}

void StudyDocument::save(const QString& path)
{
    const QString target = path.isEmpty() ? m_path : path;
    DAVIT_REQUIRE(!target.isEmpty(), "the study has no file name", "", "",
                  "use File > Save As to choose one");
    const fs::path targetAbs = fs::absolute(target.toStdString());
    const fs::path dir = targetAbs.parent_path();
    const std::string stem = targetAbs.stem().string();

    // 1. Edited bundled vessels are copied next to the study (never overwrite resources).
    Study s = m_study;
    VesselMap vessels = m_vessels;
    bool relocated = false;
    for (fs::path* p : {&s.ship, &s.boat}) {
        const auto it = vessels.find(key(*p));
        if (it == vessels.end() || !isBundled(*p) || !differsFromFile(*p, it->second))
            continue;
        const fs::path copy = dir / (stem + "-" + p->filename().string());
        Vessel v = it->second;
        v.hullFile = relativeTo(v.hullPath(), dir);
        v.baseDir = dir;
        vessels[key(copy)] = v;
        *p = copy;
        relocated = true;
    }
    s.validate();

    // 2. Vessels the study refers to whose definition differs from their file.
    for (const fs::path& p : {s.ship, s.boat}) {
        const auto it = vessels.find(key(p));
        if (it != vessels.end() && differsFromFile(p, it->second))
            writeVessel(it->second, p); // core writer, atomic; throws FileError
    }

    // 3. Generated hulls (and hulls of unknown transform) are written next to the study.
    std::vector<ImportedHull> hulls = m_imported;
    for (ImportedHull& h : hulls) {
        if (!h.sourceFile.isEmpty() && h.raw.nPanels() > 0)
            continue;
        if (h.raw.nPanels() == 0 && h.mesh.nPanels() == 0)
            continue; // nothing to write (a hull whose file could not be read keeps its entry)
        fs::path file = dir / (stem + "-" + safeName(h.name).toStdString() + ".gdf");
        for (int n = 2; std::any_of(hulls.begin(), hulls.end(),
                                    [&](const ImportedHull& o) {
                                        return &o != &h &&
                                               key(o.sourceFile.toStdString()) == key(file);
                                    });
             ++n)
            file = dir /
                   (stem + "-" + safeName(h.name).toStdString() + "-" + std::to_string(n) + ".gdf");
        if (h.raw.nPanels() == 0) { // transform unknown: the shown mesh, identity transform
            h.raw = h.mesh;
            h.scale = 1.0;
            h.offset.setZero();
            h.rotationDeg.setZero();
        }
        writeGdf(h.raw, file); // core writer, atomic
        h.sourceFile = QString::fromStdString(file.string());
    }
    hulls.erase(std::remove_if(hulls.begin(), hulls.end(),
                               [](const ImportedHull& h) { return h.sourceFile.isEmpty(); }),
                hulls.end());

    // 4. The study itself.
    s.file = targetAbs;
    writeStudyWithHulls(s, targetAbs, hulls);

    if (relocated)
        m_undo.push(new StudyEditCommand(this, m_study, s, m_vessels, vessels,
                                         tr("Copy bundled vessel next to the study"), {}));
    m_study = s;
    m_vessels = vessels;
    m_imported = std::move(hulls);
    m_path = target;
    m_undo.setClean();
    emit fileChanged(m_path);
    emit changed();
}

void StudyDocument::edit(const QString& text, const QString& field,
                         const std::function<void(Study&)>& change)
{
    Study after = m_study;
    change(after);
    after.validate(); // throws InputError: nothing pushed
    m_undo.push(
        new StudyEditCommand(this, m_study, std::move(after), m_vessels, m_vessels, text, field));
}

void StudyDocument::addImportedHull(ImportedHull hull)
{
    m_undo.push(new ImportHullCommand(this, std::move(hull)));
}

fs::path StudyDocument::vesselPath(VesselRole role) const
{
    return role == VesselRole::Ship ? m_study.ship : m_study.boat;
}

Vessel StudyDocument::vessel(VesselRole role) const
{
    DAVIT_REQUIRE(m_hasStudy, "no study is open", "", "", "open a study first");
    const fs::path p = vesselPath(role);
    const auto it = m_vessels.find(key(p));
    return it != m_vessels.end() ? it->second : readVessel(p);
}

bool StudyDocument::isVesselEdited(VesselRole role) const
{
    const fs::path p = vesselPath(role);
    const auto it = m_vessels.find(key(p));
    return it != m_vessels.end() && differsFromFile(p, it->second);
}

Vessel StudyDocument::checkedVessel(const Vessel& v, const std::string& source)
{
    return parseVessel(vesselToJson(v), source, v.baseDir);
}

void StudyDocument::editVessel(VesselRole role, const QString& text, const QString& field,
                               const std::function<void(Vessel&)>& change)
{
    const fs::path p = vesselPath(role);
    Vessel v = vessel(role); // throws when the file cannot be read
    change(v);
    Vessel checked = checkedVessel(v, p.filename().string()); // throws: nothing pushed
    VesselMap after = m_vessels;
    after[key(p)] = std::move(checked);
    m_undo.push(new StudyEditCommand(
        this, m_study, m_study, m_vessels, std::move(after), text,
        field.isEmpty() ? QString() : QString::fromStdString(key(p)) + QLatin1Char(':') + field));
}

VesselOverrides StudyDocument::vesselOverrides() const
{
    VesselOverrides o;
    for (VesselRole role : {VesselRole::Ship, VesselRole::Boat}) {
        if (!isVesselEdited(role))
            continue;
        (role == VesselRole::Ship ? o.ship : o.boat) = m_vessels.at(key(vesselPath(role)));
    }
    return o;
}

void StudyDocument::setStudyInternal(const Study& s)
{
    m_study = s;
    emit changed();
}

void StudyDocument::setStateInternal(const Study& s, const std::map<std::string, Vessel>& vessels)
{
    m_study = s;
    m_vessels = vessels;
    emit changed();
}

void StudyDocument::setImportedInternal(std::vector<ImportedHull> v)
{
    m_imported = std::move(v);
    emit changed();
}

} // namespace davit::ui
