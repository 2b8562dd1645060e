// Expressions (.ctexpr) and their timelines (.cttimeline): the files, where an expression fits
// a face, and the channels a timeline makes — envelopes, blends, clamping and variation —
// against knots worked out by hand.
#include "test_support.hpp"

#include <chartoon/animation_file.hpp>
#include <chartoon/core/express.hpp>
#include <chartoon/error.hpp>
#include <chartoon/expression.hpp>
#include <chartoon/face_io.hpp>

#include <catch2/catch.hpp>

using namespace chartoon;
using namespace chartoon::core;
namespace fs = std::filesystem;
using Knots = std::vector<Knot>;

namespace {

const fs::path repertoire = fs::path(CHARTOON_SOURCE_DIR) / "repertoire";

std::string errorOf(const std::string& text, bool timeline = false) {
    try {
        const XmlDocument doc = readXmlText(text, timeline ? "t.cttimeline" : "x.ctexpr");
        if (timeline) (void)readTimeline(doc);
        else (void)readExpression(doc);
    } catch (const Error& e) {
        return e.what();
    }
    return "(accepted)";
}

Expression expression(ExpressionBlend blend, std::vector<ExpressionTarget> targets, ExpressionEnvelope env = {1, 2, 1}) {
    Expression x;
    x.name = "x";
    x.blend = blend;
    x.envelope = env;
    x.targets = std::move(targets);
    return x;
}

// a: −1…0…1; b: 0…1…1 (an eye: open at rest).
Profile profile() {
    Profile p;
    p.add({"a", "", "", -1, 0, 1, 0});
    p.add({"b", "", "", 0, 1, 1, 0});
    return p;
}

const Knots& knots(const Animation& an, const std::string& p) {
    const Channel* c = an.find(p);
    REQUIRE(c != nullptr);
    return c->knots;
}

} // namespace

TEST_CASE("expressions: the file round-trips, and every kind of broken one is refused at its line") {
    Expression x = expression(ExpressionBlend::Overwrite, {{"eye.open", 0, 0}}, {0.07, 0.03, 0.1});
    x.feature = "eye";
    x.weight = 0.5;
    x.vary = {0.1, 0.3, 0.05};
    const fs::path f = test::outputDir() / "blink.ctexpr";
    saveExpression(x, f);
    CHECK(loadExpression(f) == x);
    CHECK(loadExpression(repertoire / "expressions/eyes/blink.ctexpr").targets.size() == 1);

    const std::string head = "<chartoon-expression format=\"1\" name=\"n\">\n";
    CHECK_THAT(errorOf("<chartoon-expression format=\"1\" blend=\"mix\">\n<target param=\"a\" value=\"1\"/>\n</chartoon-expression>"),
               Catch::Contains("x.ctexpr:1: blend is add, multiply or overwrite, not 'mix'"));
    CHECK_THAT(errorOf("<chartoon-expression format=\"1\" weight=\"2\">\n<target param=\"a\" value=\"1\"/>\n</chartoon-expression>"),
               Catch::Contains("weight must be from 0 to 1, not 2"));
    CHECK_THAT(errorOf(head + "<envelope onset=\"-1\"/>\n<target param=\"a\" value=\"1\"/>\n</chartoon-expression>"),
               Catch::Contains("x.ctexpr:2: <envelope> onset must be from 0"));
    CHECK_THAT(errorOf(head + "<target param=\"a\" value=\"1\"/>\n<target param=\"a\" value=\"0\"/>\n</chartoon-expression>"),
               Catch::Contains("x.ctexpr:3: a second target for 'a'"));
    CHECK_THAT(errorOf(head + "<target param=\"a\"/>\n</chartoon-expression>"), Catch::Contains("x.ctexpr:2: <target> needs the attribute 'value'"));
    CHECK_THAT(errorOf(head + "</chartoon-expression>"), Catch::Contains("x.ctexpr:1: an expression needs at least one <target>"));
    CHECK_THAT(errorOf(head + "<knot t=\"0\"/>\n<target param=\"a\" value=\"1\"/>\n</chartoon-expression>"),
               Catch::Contains("x.ctexpr:2: unknown element <knot> in <chartoon-expression>"));
    CHECK_THAT(errorOf(head + "<vary timing=\"3\"/>\n<target param=\"a\" value=\"1\"/>\n</chartoon-expression>"),
               Catch::Contains("x.ctexpr:2: <vary> timing must be from 0 to 1, not 3"));

    ExpressionTimeline t;
    t.name = "tl";
    t.entries.push_back({fs::absolute(test::outputDir() / "blink.ctexpr"), 1.5, 0.5, 0.2, "left.", 0});
    const fs::path tf = test::outputDir() / "sub" / "a.cttimeline";
    fs::create_directories(tf.parent_path());
    saveTimeline(t, tf);
    CHECK_THAT(test::readFile(tf), Catch::Contains("file=\"../blink.ctexpr\""));
    CHECK(loadTimeline(tf) == t);
    const std::string th = "<chartoon-timeline format=\"1\">\n";
    CHECK_THAT(errorOf(th + "<expression start=\"1\"/>\n</chartoon-timeline>", true), Catch::Contains("t.cttimeline:2: <expression> needs the attribute 'file'"));
    CHECK_THAT(errorOf(th + "<expression file=\"a.ctexpr\" intensity=\"1.5\"/>\n</chartoon-timeline>", true),
               Catch::Contains("t.cttimeline:2: <expression> intensity must be from 0 to 1, not 1.5"));
    CHECK_THAT(errorOf(th + "<expression file=\"a.ctexpr\" start=\"-2\"/>\n</chartoon-timeline>", true),
               Catch::Contains("t.cttimeline:2: <expression> start must be from 0"));
}

TEST_CASE("expressions: the envelope rises, holds and falls") {
    const ExpressionEnvelope e{0.5, 1, 2};
    CHECK(e.at(-0.1) == 0);
    CHECK(e.at(0.25) == 0.5);
    CHECK(e.at(1) == 1);
    CHECK(e.at(2.5) == 0.5);
    CHECK(e.at(3.5) == 0);
    CHECK(e.at(4) == 0);
    CHECK(ExpressionEnvelope{0, 1, 0}.at(0) == 1); // no onset: at full at once
    // Just before a phase of no time, the value from before it: a jump at 0 s and at 1 s.
    CHECK(ExpressionEnvelope{0, 1, 0}.at(0, true) == 0);
    CHECK(ExpressionEnvelope{0, 1, 0}.at(1, true) == 1);
    CHECK(ExpressionEnvelope{0, 1, 0}.at(1) == 0);
    CHECK(e.at(0.25, true) == 0.5); // inside a phase both sides agree
}

TEST_CASE("expressions: an expression fits a face under the prefixes its feature was inserted with") {
    const Face round = loadFace(repertoire / "faces/round.ctface", test::plugins());
    const Expression blink = loadExpression(repertoire / "expressions/eyes/blink.ctexpr");
    const Expression smile = loadExpression(repertoire / "expressions/mouths/smile.ctexpr");
    CHECK(fittingPrefixes(blink, round.profile) == std::vector<std::string>{"left.", "right."});
    CHECK(fittingPrefixes(smile, round.profile) == std::vector<std::string>{""});
    // Whole words only.
    Profile p;
    p.add({"xeye.open", "", "", 0, 1, 1, 0});
    p.add({"left.eye.open", "", "", 0, 1, 1, 0});
    CHECK(fittingPrefixes(blink, p) == std::vector<std::string>{"left."});
    // One target of two is enough to fit; the other is what it lacks.
    Profile q;
    q.add({"mouth.smile", "", "", -1, 0, 1, 0});
    CHECK(fittingPrefixes(smile, q) == std::vector<std::string>{""});
    CHECK(missingTargets(smile, q, "") == std::vector<std::string>{"mouth.open"});
    CHECK(missingTargets(smile, round.profile, "").empty());
    Profile none;
    none.add({"nose.flare", "", "", 0, 0, 1, 0});
    CHECK(fittingPrefixes(smile, none).empty());
    CHECK(whyNoFit(smile) == "the face has none of mouth.smile, mouth.open under any prefix");
}

TEST_CASE("expressions: on a face lacking some of its parameters, the rest is applied and the lack is warned") {
    // Hand-worked: the smile (add; onset 0.4, apex 1.2, offset 0.5) of mouth.smile 0.8 and
    // mouth.open 0.15 at intensity 0.5 on a face with only mouth.smile (neutral 0): 0.4 at the apex.
    const Expression smile = loadExpression(repertoire / "expressions/mouths/smile.ctexpr");
    Profile q;
    q.add({"mouth.smile", "", "", -1, 0, 1, 0});
    Diagnostics w;
    const Animation a = express({{&smile, 1, 0.5, -1, "", "t.cttimeline:2"}}, q, {}, &w);
    REQUIRE(a.channels.size() == 1);
    CHECK(a.find("mouth.smile")->knots == Knots{{1, 0}, {1.4, 0.4}, {2.6, 0.4}, {3.1, 0}});
    REQUIRE(w.warnings().size() == 1);
    CHECK_THAT(w.warnings()[0].what(), Catch::Contains("t.cttimeline:2: 'smile': the face has no mouth.open; the rest of it applied"));
}

TEST_CASE("expressions: one expression's channel is the neutral plus the envelope times the intensity times the distance") {
    const Profile p = profile();
    const Expression x = expression(ExpressionBlend::Add, {{"a", 0.8, 0}}, {0.4, 1.2, 0.5});
    const Animation an = express({{&x, 0.5, 0.5, -1, "", ""}}, p, {});
    CHECK(knots(an, "a") == Knots{{0.5, 0}, {0.9, 0.4}, {2.1, 0.4}, {2.6, 0}});
    // A hold instead of the apex.
    const Animation held = express({{&x, 0, 1, 0.2, "", ""}}, p, {});
    CHECK(knots(held, "a") == Knots{{0, 0}, {0.4, 0.8}, {0.6, 0.8}, {1.1, 0}});
}

TEST_CASE("expressions: overlapping expressions blend by their modes, and the sum is clamped with a knot where it meets the range") {
    const Profile p = profile();
    // Two adds on a (−1…1) from 0 and 1 s, each 0.6 at full (1 s up, 2 s held, 1 s down):
    // 0.6 at 1 s; from 1 to 2 s the second rises, the sum reaching 1 at 1 + 0.4/0.6 s; 1.2 clamped to 1 until 3 s, …
    const Expression up = expression(ExpressionBlend::Add, {{"a", 0.6, 0}});
    const Animation sum = express({{&up, 0, 1, -1, "", ""}, {&up, 1, 1, -1, "", ""}}, p, {});
    const auto& k = knots(sum, "a");
    CHECK(sum.find("a")->valueAt(1, 0) == Approx(0.6));
    CHECK(sum.find("a")->valueAt(1.5, 0) == Approx(0.9));
    CHECK(sum.find("a")->valueAt(2.5, 0) == Approx(1)); // 1.2, clamped
    CHECK(std::find_if(k.begin(), k.end(), [](const Knot& n) { return std::abs(n.time - (1 + 0.4 / 0.6)) < 1e-9 && n.value == 1; }) != k.end());
    CHECK(sum.find("a")->valueAt(3.5, 0) == Approx(0.9)); // the first falling (0.3), the second held (0.6)
    CHECK(sum.find("a")->valueAt(5, 0) == 0);

    // Multiply halves what the add made; overwrite pulls the eye shut whatever opened it.
    const Expression half = expression(ExpressionBlend::Multiply, {{"a", 0.5, 0}}, {0, 10, 0});
    const Animation product = express({{&up, 0, 1, -1, "", ""}, {&half, 0, 1, -1, "", ""}}, p, {});
    CHECK(product.find("a")->valueAt(2, 0) == Approx(0.3));
    CHECK(product.find("a")->valueAt(0.5, 0) == Approx(0.15).margin(0.011)); // sampled at 100 Hz: 0.3 × ½ at 0.5 s
    const Expression shut = expression(ExpressionBlend::Overwrite, {{"b", 0, 0}}, {0.1, 0.1, 0.1});
    const Expression wide = expression(ExpressionBlend::Add, {{"b", 1, 0}});
    const Animation blink = express({{&wide, 0, 1, -1, "", ""}, {&shut, 1.5, 1, -1, "", ""}}, p, {});
    CHECK(blink.find("b")->valueAt(1.65, 1) == Approx(0)); // shut at the apex
    CHECK(blink.find("b")->valueAt(1.55, 1) == Approx(0.5).margin(0.011)); // half way down
    CHECK(blink.find("b")->valueAt(2.5, 1) == 1);
    // At a weight of ½ the overwrite goes half way.
    Expression soft = shut;
    soft.weight = 0.5;
    CHECK(express({{&soft, 0, 1, -1, "", ""}}, p, {}).find("b")->valueAt(0.15, 1) == Approx(0.5));
}

TEST_CASE("expressions: --vary draws each instance within its expression's bounds, the same for the same seed") {
    const Profile p = profile();
    Expression x = expression(ExpressionBlend::Add, {{"a", 0.5, 0}}, {1, 1, 1});
    x.vary = {0.2, 0.3, 0.1};
    std::vector<ExpressionUse> uses;
    for (int i = 0; i < 10; ++i) uses.push_back({&x, i * 5.0, 0.8, -1, "", ""});
    ExpressOptions o;
    o.varySeed = 7;
    const Animation a1 = express(uses, p, o), a2 = express(uses, p, o);
    CHECK(a1 == a2);
    o.varySeed = 8;
    CHECK_FALSE(express(uses, p, o) == a1);
    // Each instance's peak: 0.8 × 0.5 = 0.4, times (1 ± 0.2) for the intensity and (1 ± 0.1) for the value.
    std::set<double> peaks;
    for (int i = 0; i < 10; ++i) {
        double peak = 0;
        for (double t = i * 5.0; t < i * 5.0 + 5; t += 0.01) peak = std::max(peak, a1.find("a")->valueAt(t, 0));
        CHECK(peak >= 0.4 * 0.8 * 0.9 - 1e-9);
        CHECK(peak <= 0.4 * 1.2 * 1.1 + 1e-9);
        peaks.insert(std::round(peak * 1e6));
    }
    CHECK(peaks.size() >= 8); // ten smiles are not ten copies
    // Without a seed, exactly as written.
    CHECK(express(uses, p, {}).find("a")->valueAt(1.5, 0) == Approx(0.4));
}

TEST_CASE("expressions: a timeline plays on the round face, both eyes blinking, one winking; what does not fit is said") {
    const Face round = loadFace(repertoire / "faces/round.ctface", test::plugins());
    const fs::path file = repertoire / "expressions/timelines/greeting.cttimeline";
    Diagnostics warnings;
    const Animation an = expressTimeline(loadTimeline(file), file.string(), round.profile, {}, &warnings);
    CHECK(warnings.warnings().empty());
    CHECK(an.name == "greeting");
    // Both eyes shut at 1.6 + 0.07 s; only the right one at 2.6 + 0.07 s, held 0.25 s.
    CHECK(an.find("left.eye.open")->valueAt(1.68, 1) == Approx(0));
    CHECK(an.find("right.eye.open")->valueAt(1.68, 1) == Approx(0));
    CHECK(an.find("left.eye.open")->valueAt(2.8, 1) == 1);
    CHECK(an.find("right.eye.open")->valueAt(2.8, 1) == Approx(0));
    CHECK(an.find("mouth.smile")->valueAt(1.5, 0) == Approx(0.8));
    // The default face has no eye.open: those entries are left out, each named at its line.
    const Face def = loadFace(repertoire / "faces/default.ctface", test::plugins());
    Diagnostics lacking;
    const Animation d = expressTimeline(loadTimeline(file), file.string(), def.profile, {}, &lacking);
    REQUIRE(lacking.warnings().size() == 2);
    CHECK_THAT(lacking.warnings()[0].what(), Catch::Contains("greeting.cttimeline:8: 'blink' fits no part of the face (the face has none of eye.open"));
    CHECK_THAT(lacking.warnings()[1].what(), Catch::Contains("greeting.cttimeline:9: 'blink' does not fit the face under the prefix 'right.'"));
    CHECK(d.find("mouth.smile") != nullptr);
    // An entry whose file is missing is refused at its line.
    ExpressionTimeline broken;
    broken.entries.push_back({repertoire / "expressions/none.ctexpr", 0, 1, -1, "", 3});
    CHECK_THROWS_WITH(expressTimeline(broken, "b.cttimeline", round.profile, {}), Catch::Contains("b.cttimeline:3: the expression of this entry cannot be read"));
}

TEST_CASE("expressions: inserted at the score's cursor, an expression adds to what the channels do, as one undoable step") {
    Profile p = profile();
    AnimationFile f;
    f.animation.channels.push_back({"a", {{0, 0}, {2, 0.4}, {4, 0}}});
    AnimationDocument doc(std::move(f));
    const std::string before = writeXmlText(animationFileToXml(doc.content(), "x.ctanim"));
    const Expression up = expression(ExpressionBlend::Add, {{"a", 0.5, 0}}, {1, 1, 1}); // 1 s up, 1 held, 1 down
    const auto changed = insertExpression(doc, p, up, 1, 1);
    CHECK(changed == std::vector<std::string>{"a"});
    CHECK(doc.undoDescription() == "Insert expression 'x' at 1 s");
    // At 2 s: 0.4 there plus the full 0.5 = 0.9; at 3 s: 0.2 + 0.5 = 0.7; after 4 s as before.
    const Channel& a = *doc.animation().find("a");
    CHECK(a.valueAt(2, 0) == Approx(0.9));
    CHECK(a.valueAt(3, 0) == Approx(0.7));
    CHECK(a.valueAt(1.5, 0) == Approx(0.3 + 0.25));
    CHECK(a.valueAt(4.5, 0) == 0);
    // Clamped: a second one on top reaches past 1 at 2 s.
    insertExpression(doc, p, up, 1, 1);
    CHECK(doc.animation().find("a")->valueAt(2, 0) == 1);
    doc.undo();
    doc.undo();
    CHECK(writeXmlText(animationFileToXml(doc.content(), "x.ctanim")) == before);
    // A parameter without a channel gets the expression's own; one that fits nothing is refused.
    const Expression eye = expression(ExpressionBlend::Overwrite, {{"b", 0, 0}}, {0.1, 0, 0.1});
    insertExpression(doc, p, eye, 0.5);
    CHECK(doc.animation().find("b")->knots == Knots{{0.5, 1}, {0.6, 0}, {0.7, 1}});
    const Expression none = expression(ExpressionBlend::Add, {{"c", 1, 0}});
    CHECK_THROWS_WITH(insertExpression(doc, p, none, 0), Catch::Contains("fits no part of the face"));
}

TEST_CASE("expressions: a phase of no time is a jump; an envelope of no time is refused") {
    const Profile p = profile();
    const Expression snap = expression(ExpressionBlend::Add, {{"a", 0.8, 0}}, {0, 0.5, 0});
    CHECK(knots(express({{&snap, 1, 1, -1, "", ""}}, p, {}), "a") == Knots{{1, 0}, {1, 0.8}, {1.5, 0.8}, {1.5, 0}});
    // Over another, the jump stays a jump.
    const Expression base = expression(ExpressionBlend::Add, {{"a", 0.1, 0}}, {0, 3, 0});
    const Animation both = express({{&base, 0, 1, -1, "", ""}, {&snap, 1, 1, -1, "", ""}}, p, {});
    CHECK(both.find("a")->valueAt(0.99, 0) == Approx(0.1));
    CHECK(both.find("a")->valueAt(1, 0) == Approx(0.9));
    CHECK(both.find("a")->valueAt(1.51, 0) == Approx(0.1));
    CHECK_THAT(errorOf("<chartoon-expression format=\"1\">\n<envelope onset=\"0\" apex=\"0\" offset=\"0\"/>\n<target param=\"a\" value=\"1\"/>\n</chartoon-expression>"),
               Catch::Contains("x.ctexpr:1: its envelope lasts 0 s"));
}

TEST_CASE("expressions: what does not fit says why, both eyes of one varied blink stay together, a hold asked for is kept") {
    const Face round = loadFace(repertoire / "faces/round.ctface", test::plugins());
    // Targets of two features: each part gets what it has, and what it lacks is said per part.
    Expression surprise = expression(ExpressionBlend::Add, {{"mouth.open", 1, 0}, {"brow.arch", 1, 0}});
    Diagnostics w;
    const Animation both = express({{&surprise, 0, 1, -1, "", "t:1"}}, round.profile, {}, &w);
    CHECK(both.find("mouth.open"));
    CHECK(both.find("left.brow.arch"));
    CHECK(both.find("right.brow.arch"));
    REQUIRE(w.warnings().size() == 3);
    std::string said;
    for (const auto& e : w.warnings()) said += std::string(e.what()) + "\n";
    CHECK_THAT(said, Catch::Contains("t:1: 'x' under 'left.': the face has no left.mouth.open; the rest of it applied"));
    CHECK_THAT(said, Catch::Contains("t:1: 'x' under 'right.': the face has no right.mouth.open; the rest of it applied"));
    CHECK_THAT(said, Catch::Contains("t:1: 'x': the face has no brow.arch; the rest of it applied"));
    Expression blink = loadExpression(repertoire / "expressions/eyes/blink.ctexpr");
    blink.vary = {0.3, 0.5, 0.2};
    ExpressOptions o;
    o.varySeed = 3;
    const Animation a = express({{&blink, 1, 1, 0.2, "", ""}}, round.profile, o);
    CHECK(a.find("left.eye.open")->knots == a.find("right.eye.open")->knots);
    // The hold of 0.2 s is kept: shut (at full intensity or less) across the whole of it.
    const auto& k = a.find("left.eye.open")->knots;
    REQUIRE(k.size() == 4);
    CHECK(k[2].time - k[1].time == Approx(0.2));
    // Every unreadable entry of a timeline is said at once.
    ExpressionTimeline broken;
    broken.entries.push_back({repertoire / "expressions/none.ctexpr", 0, 1, -1, "", 3});
    broken.entries.push_back({repertoire / "faces/round.ctface", 0, 1, -1, "", 4});
    try {
        expressTimeline(broken, "b.cttimeline", round.profile, {});
        FAIL("accepted");
    } catch (const Error& e) {
        CHECK_THAT(e.what(), Catch::Contains("b.cttimeline:3:"));
        CHECK_THAT(e.what(), Catch::Contains("b.cttimeline:4:"));
    }
}
