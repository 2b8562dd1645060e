// The bundled repertoire as content: every feature has variants that share its control
// mechanism, every feature has its expressions and they fit every variant, mirrored eyes look
// the same way, lids do not cross, and the basic expressions look as their goldens do
// (docs/repertoire.md).
#include "test_support.hpp"

#include <chartoon/core/express.hpp>
#include <chartoon/expression.hpp>
#include <chartoon/face_io.hpp>
#include <chartoon/part.hpp>
#include <chartoon/pose.hpp>
#include <chartoon/sheets/contact_sheet.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <set>

using namespace chartoon;
namespace fs = std::filesystem;

namespace {

const fs::path repertoire = fs::path(CHARTOON_SOURCE_DIR) / "repertoire";
const std::vector<std::string> basic = {"happiness", "sadness", "surprise", "fear", "anger", "disgust"};

std::vector<fs::path> filesIn(const fs::path& dir, const std::string& ext, bool recursive = false) {
    std::vector<fs::path> out;
    if (recursive) {
        for (const auto& e : fs::recursive_directory_iterator(dir))
            if (e.path().extension() == ext) out.push_back(e.path());
    } else {
        for (const auto& e : fs::directory_iterator(dir))
            if (e.path().extension() == ext) out.push_back(e.path());
    }
    std::sort(out.begin(), out.end());
    return out;
}

// The features with a shared mechanism: the folders of repertoire/features.
std::vector<std::string> features() {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(repertoire / "features"))
        if (e.is_directory()) out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
}

std::set<std::string> ids(const Profile& p) {
    std::set<std::string> out;
    for (const auto& x : p.parameters()) out.insert(x.id);
    return out;
}

Face card(const std::string& feature, const std::string& variant) {
    return loadFace(repertoire / "faces/cards" / (feature + "-" + variant + ".ctface"), test::plugins());
}

} // namespace

TEST_CASE("repertoire: five features of four variants or more, every variant with its feature's parameters") {
    const auto fs_ = features();
    CHECK(fs_ == std::vector<std::string>{"brows", "ears", "eyes", "mouths", "noses"});
    for (const auto& f : fs_) {
        const auto parts = filesIn(repertoire / "features" / f, ".ctpart");
        INFO(f);
        CHECK(parts.size() >= 4);
        std::set<std::string> first;
        for (const auto& p : parts) {
            Diagnostics warnings;
            const Part part = loadPart(p, test::plugins(), &warnings);
            INFO(p);
            CHECK(warnings.warnings().empty());
            if (first.empty()) first = ids(part.parameters);
            CHECK(ids(part.parameters) == first);
            // Each variant has its card, assembled from it (repertoire/assemble.sh).
            const Face c = card(f, p.stem().string());
            CHECK(c.profile.size() >= part.parameters.size());
        }
    }
}

TEST_CASE("repertoire: every feature has the basic expressions, eyes and brows a blink, mouths the nine visemes, each fitting every variant whole") {
    for (const auto& f : features()) {
        std::vector<fs::path> xs;
        for (const auto& b : basic) xs.push_back(repertoire / "expressions" / f / (b + ".ctexpr"));
        if (f == "eyes" || f == "brows") xs.push_back(repertoire / "expressions" / f / "blink.ctexpr");
        if (f == "mouths")
            for (const char* v : {"A", "B", "C", "D", "E", "F", "G", "H", "X"}) xs.push_back(repertoire / "expressions/mouths/visemes" / (std::string(v) + ".ctexpr"));
        for (const auto& part : filesIn(repertoire / "features" / f, ".ctpart")) {
            const Face c = card(f, part.stem().string());
            for (const auto& file : xs) {
                INFO(file << " on " << part);
                REQUIRE(fs::exists(file));
                const Expression x = loadExpression(file);
                const auto prefixes = core::fittingPrefixes(x, c.profile);
                // A pair is a pair: both eyes, both brows, both ears.
                CHECK(prefixes.size() == (f == "mouths" || f == "noses" ? 1u : 2u));
                for (const auto& p : prefixes) CHECK(core::missingTargets(x, c.profile, p).empty());
            }
        }
    }
}

TEST_CASE("repertoire: every expression reads without a warning and fits a bundled face") {
    std::vector<Profile> profiles;
    for (const auto& f : filesIn(repertoire / "faces", ".ctface", true)) profiles.push_back(loadFace(f, test::plugins()).profile);
    const auto all = filesIn(repertoire / "expressions", ".ctexpr", true);
    CHECK(all.size() >= 5 * 6 + 2 + 9);
    for (const auto& file : all) {
        INFO(file);
        Diagnostics warnings;
        const Expression x = loadExpression(file, &warnings);
        CHECK(warnings.warnings().empty());
        CHECK(std::any_of(profiles.begin(), profiles.end(), [&](const Profile& p) { return !core::fittingPrefixes(x, p).empty(); }));
    }
}

TEST_CASE("repertoire: an expression's apex, worked out by hand on a card") {
    const Face eyes = card("eyes", "round");
    // Happiness (add) at intensity 0.5: eye.open from its neutral 0.8 half way to 0.6, the lower
    // lid from 0 half way to 0.55, on both eyes; the gaze untouched.
    const Expression happy = loadExpression(repertoire / "expressions/eyes/happiness.ctexpr");
    const ParameterValues v = sheets::valuesAtApex(eyes, happy, 0.5);
    for (const char* side : {"left.", "right."}) {
        CHECK(v.get(std::string(side) + "eye.open") == Approx(0.7));
        CHECK(v.get(std::string(side) + "eye.lower") == Approx(0.275));
        CHECK(v.get(std::string(side) + "gaze.x") == 0);
    }
    // The blink overwrites: shut at full intensity, half way from 0.8 at 0.5.
    const Expression blink = loadExpression(repertoire / "expressions/eyes/blink.ctexpr");
    CHECK(sheets::valuesAtApex(eyes, blink, 1).get("left.eye.open") == 0);
    CHECK(sheets::valuesAtApex(eyes, blink, 0.5).get("right.eye.open") == Approx(0.4));
}

TEST_CASE("repertoire: mirrored eyes look the same way on screen, and their lids never cross in a basic expression") {
    for (const auto& part : filesIn(repertoire / "features/eyes", ".ctpart")) {
        const Face c = card("eyes", part.stem().string());
        INFO(part);
        const std::string pupil = part.stem() == "dot" ? "dot" : "pupil";
        auto centre = [&](const ParameterValues& v, const std::string& side) {
            const Pose p = pose(c, v);
            const PosedComponent* k = p.find(side + pupil);
            REQUIRE(k);
            return k->points.at(0);
        };
        ParameterValues rest(c.profile), right(c.profile), down(c.profile);
        right.set("left.gaze.x", 1);
        right.set("right.gaze.x", 1);
        down.set("left.gaze.y", 1);
        down.set("right.gaze.y", 1);
        for (const char* side : {"left.", "right."}) {
            CHECK(centre(right, side).x > centre(rest, side).x + 3); // "Look right": to the screen's right, both
            CHECK(centre(down, side).y > centre(rest, side).y + 2);  // "Look down": y grows downwards
        }
        // The upper lid's middle stays above the lower's, with the eye showing between them.
        for (const auto& b : basic) {
            const Expression x = loadExpression(repertoire / "expressions/eyes" / (b + ".ctexpr"));
            const Pose p = pose(c, sheets::valuesAtApex(c, x, 1));
            for (const char* side : {"left.", "right."}) {
                INFO(b << " " << side);
                const double upper = p.find(std::string(side) + "lid.upper")->points.at(2).y;
                const double lower = p.find(std::string(side) + "lid.lower")->points.at(2).y;
                CHECK(lower - upper > 8);
            }
        }
    }
}

TEST_CASE("repertoire: the basic expressions on one variant of each feature look as their goldens") {
    const std::map<std::string, std::string> first = {{"eyes", "round"}, {"brows", "joint"}, {"mouths", "lips"}, {"noses", "long"}, {"ears", "cat"}};
    for (const auto& [feature, variant] : first) {
        INFO(feature);
        const Face c = card(feature, variant);
        std::vector<Expression> xs;
        for (const auto& b : basic) xs.push_back(loadExpression(repertoire / "expressions" / feature / (b + ".ctexpr")));
        std::vector<sheets::SheetColumn> columns{{"neutral", nullptr}};
        for (const auto& x : xs) columns.push_back({x.name, &x});
        sheets::SheetOptions o;
        o.labels = false;
        o.cellWidth = 160;
        o.cellHeight = feature == "ears" ? 128 : 80;
        const RasterCanvas shot = sheets::drawContactSheet({{variant, &c}}, columns, o);
        const std::string name = "expressions-" + feature + ".png";
        const fs::path actual = test::outputDir() / name, golden = fs::path(CHARTOON_GOLDEN_DIR) / name;
        shot.writePng(actual);
        if (std::getenv("CHARTOON_UPDATE_GOLDENS")) {
            shot.writePng(golden);
            continue;
        }
        REQUIRE(fs::exists(golden));
        const fs::path diff = test::outputDir() / ("expressions-" + feature + "-diff.png");
        const auto d = test::compareImages(shot, RasterCanvas::readPng(golden), 3, diff);
        INFO("actual " << actual << ", the difference in " << diff);
        CHECK_FALSE(d.sizeMismatch);
        CHECK(d.differing <= 20);
    }
}

namespace {

// The lips: the components seen at rest that the mouth's opening, width or upper lip move.
// Their bounds say how wide and how open the mouth is, whatever the face calls its parts.
Bounds lipsOf(const Face& face, const std::string& prefix, const ParameterValues& v) {
    const Pose rest = pose(face, ParameterValues(face.profile)), now = pose(face, v);
    std::vector<Pose> moved;
    for (const char* p : {"mouth.open", "mouth.wide", "mouth.upper"}) {
        ParameterValues m(face.profile);
        m.set(prefix + p, 1);
        moved.push_back(pose(face, m));
    }
    Bounds b;
    for (std::size_t i = 0; i < rest.components.size(); ++i)
        if (rest.components[i].visible &&
            std::any_of(moved.begin(), moved.end(), [&](const Pose& m) { return m.components[i].points != rest.components[i].points; }))
            b.include(now.components[i].bounds());
    return b;
}

} // namespace

TEST_CASE("repertoire: every bundled face and production speaks the nine shapes: A pressed, E and F rounded, D wide open, G's upper lip up") {
    std::vector<fs::path> faces = filesIn(repertoire / "faces", ".ctface");
    // Bare heads (bases/) are what features are inserted into: they have no mouth.
    for (const auto& f : filesIn(repertoire / "productions", ".ctface", true))
        if (f.parent_path().filename() != "bases") faces.push_back(f);
    REQUIRE(faces.size() >= 15);
    std::map<std::string, Expression> shape;
    for (const char* v : {"A", "C", "D", "E", "F", "G", "X"}) shape[v] = loadExpression(repertoire / "expressions/mouths/visemes" / (std::string(v) + ".ctexpr"));
    for (const auto& file : faces) {
        INFO(file);
        const Face face = loadFace(file, test::plugins());
        const auto prefixes = core::fittingPrefixes(shape["A"], face.profile);
        REQUIRE(prefixes.size() == 1);
        // open, wide (rounded below 0) and the upper lip: what the shapes need, none missing.
        CHECK(core::missingTargets(shape["A"], face.profile, prefixes[0]).empty());
        std::map<std::string, Bounds> lips;
        for (const auto& [name, x] : shape) {
            ParameterValues v(face.profile);
            for (const auto& t : x.targets) v.set(prefixes[0] + t.parameter, t.value);
            lips[name] = lipsOf(face, prefixes[0], v);
        }
        const double w = lips["X"].width(), h = lips["X"].height();
        REQUIRE(w > 0);
        // A presses the lips: narrower than at rest, not the rest again.
        CHECK(lips["A"].width() < w * 0.99);
        // E and F round the lips: narrower than at rest, F the more; E opens, F hardly.
        CHECK(lips["E"].width() < w * 0.95);
        CHECK(lips["F"].width() < lips["E"].width() * 0.95);
        CHECK(lips["E"].height() > h * 1.1);
        // D is wide open, more than C; C more than rest.
        CHECK(lips["C"].height() > h * 1.1);
        CHECK(lips["D"].height() > lips["C"].height() * 1.1);
        // G lifts the upper lip off the teeth: the lips' top is higher than at rest.
        CHECK(lips["G"].minY < lips["X"].minY - 0.01 * w);
    }
}
