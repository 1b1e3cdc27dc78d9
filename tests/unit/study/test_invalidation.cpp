// The one rule of what an edit invalidates (study/invalidation.h, issue 18), on the demo study
// and its vessels: every field class lands at its level, a combination at the highest of its
// parts, and the session without results needs a run. Each expected level is the rule of the
// header, field by field: it fails when a field that enters the panel method is treated as a
// motions-only or sea-only change (the GUI would then show stale results) or the other way.
#include "base/error.h"
#include "base/units.h"
#include "motion/vessel.h"
#include "study/invalidation.h"
#include "study/study.h"
#include "study/study_session.h"

#include <QtTest>

using namespace davit;

class TestInvalidation : public QObject {
    Q_OBJECT
private slots:
    void initTestCase()
    {
        m_base.study = readStudy(demoStudyPath());
        m_base.ship = readVessel(m_base.study.ship);
        m_base.boat = readVessel(m_base.study.boat);
    }

    void studyFields_data()
    {
        QTest::addColumn<int>("field");
        QTest::addColumn<int>("expected");
        const auto row = [](const char* name, int field, Invalidation i) {
            QTest::newRow(name) << field << static_cast<int>(i);
        };
        row("nothing", 0, Invalidation::None);
        row("name and file", 1, Invalidation::None);
        row("limit", 2, Invalidation::Limits);
        row("statistic", 3, Invalidation::Limits);
        row("sea Hs", 4, Invalidation::Statistics);
        row("sea spreading", 5, Invalidation::Statistics);
        row("sea name", 6, Invalidation::Statistics);
        row("gap", 7, Invalidation::Hydro);
        row("speeds", 8, Invalidation::Hydro);
        row("omega grid", 9, Invalidation::Hydro);
        row("rho", 10, Invalidation::Hydro);
        row("crane tip height", 11, Invalidation::Hydro);
        row("sea and gap", 12, Invalidation::Hydro);
        row("limit and sea", 13, Invalidation::Statistics);
    }
    void studyFields()
    {
        QFETCH(int, field);
        QFETCH(int, expected);
        StudyInputs after = m_base;
        Study& s = after.study;
        switch (field) {
        case 1: s.name = "renamed", s.file = "/elsewhere/x.davit"; break;
        case 2: s.limits["ship_roll"] = 3.0; break;
        case 3: s.statistic = s.statistic == "rms" ? "significant" : "rms"; break;
        case 4: s.sea.hs *= 1.5; break;
        case 5: s.sea.spreadingS = 2.0; break;
        case 6: s.sea.name = "another sea"; break;
        case 7: s.placement.gap += 0.5; break;
        case 8: s.speeds.push_back(knotsToMs(14.0)); break;
        case 9: s.omegas.pop_back(); break;
        case 10: s.rho = 1000.0; break;
        case 11: s.crane.tipHeight = 9.0; break;
        case 12: s.sea.hs *= 1.5, s.placement.gap += 0.5; break;
        case 13: s.limits["ship_roll"] = 3.0, s.sea.tp += 1.0; break;
        default: break;
        }
        QCOMPARE(static_cast<int>(invalidation(m_base, after)), expected);
    }

    void vesselFields_data()
    {
        QTest::addColumn<int>("field");
        QTest::addColumn<int>("expected");
        const auto row = [](const char* name, int field, Invalidation i) {
            QTest::newRow(name) << field << static_cast<int>(i);
        };
        row("boat mass", 0, Invalidation::Motions);
        row("ship centre of gravity", 1, Invalidation::Motions);
        row("boat roll damping", 2, Invalidation::Motions);
        row("ship bilge keels", 3, Invalidation::Motions);
        row("boat external stiffness", 4, Invalidation::Motions);
        row("boat mass and sea", 5, Invalidation::Motions);
        row("boat draft", 6, Invalidation::Hydro);
        row("ship trim", 7, Invalidation::Hydro);
        row("boat lifting point", 8, Invalidation::Hydro);
        row("ship hull from another folder", 9, Invalidation::Hydro);
        row("boat mass and gap", 10, Invalidation::Hydro);
    }
    void vesselFields()
    {
        QFETCH(int, field);
        QFETCH(int, expected);
        StudyInputs after = m_base;
        switch (field) {
        case 0: after.boat.mass *= 1.1; break;
        case 1: after.ship.centreOfGravity.z() += 0.2; break;
        case 2: after.boat.rollDamping.percentCritical += 1.0; break;
        case 3: after.ship.appendages.bilgeKeels.push_back({10.0, 0.4, {0.0, -5.0, -3.0}}); break;
        case 4: after.boat.externalStiffness(1, 1) = 1e4; break;
        case 5: after.boat.mass *= 1.1, after.study.sea.hs *= 2.0; break;
        case 6: after.boat.draft += 0.05; break;
        case 7: after.ship.trim = degToRad(0.5); break;
        case 8: after.boat.points["lifting_point"].x() += 0.3; break;
        case 9: after.ship.baseDir = "/another/folder"; break;
        case 10: after.boat.mass *= 1.1, after.study.placement.gap += 0.5; break;
        default: break;
        }
        QCOMPARE(static_cast<int>(invalidation(m_base, after)), expected);
    }

    void sessionWithoutResultsNeedsARun()
    {
        StudySession session(m_base.study);
        QVERIFY(!session.hasResults());
        QCOMPARE(session.pending(), Invalidation::Hydro);
        QVERIFY_THROWS_EXCEPTION(InputError, session.grids(Statistic::Rms));
    }

private:
    StudyInputs m_base;
};

QTEST_GUILESS_MAIN(TestInvalidation)
#include "test_invalidation.moc"
