// Every editing command: do → undo restores the document exactly, redo re-applies it
// exactly (compared as saved files); a drag merges into one step; a refused command
// changes nothing.
#include "test_support.hpp"

#include <chartoon/core/commands.hpp>
#include <chartoon/core/document.hpp>
#include <chartoon/core/parts.hpp>
#include <chartoon/core/selection.hpp>
#include <chartoon/error.hpp>
#include <chartoon/face_io.hpp>
#include <chartoon/part.hpp>
#include <chartoon/pose.hpp>

#include <catch2/catch.hpp>

#include <functional>

using namespace chartoon;
using namespace chartoon::core;
namespace fs = std::filesystem;

namespace {

Document openRepertoire(const char* name) {
    return Document::open(fs::path(CHARTOON_SOURCE_DIR) / "repertoire/faces" / name, test::plugins());
}

std::string saved(const Document& d) { return writeXmlText(faceToXml(d.face(), CHARTOON_SOURCE_DIR)); }

void checkUndoRedo(const char* faceName, const std::string& what, const std::function<void(Document&)>& command) {
    INFO(what << " on " << faceName);
    Document doc = openRepertoire(faceName);
    const std::string before = saved(doc);
    command(doc);
    const std::string after = saved(doc);
    CHECK(after != before);
    CHECK(doc.modified());
    CHECK_FALSE(doc.history().undoDescription().empty());
    // A case may take several steps: all of them come undone, and back.
    const std::size_t steps = doc.history().undoCount();
    REQUIRE(steps >= 1);
    for (std::size_t i = 0; i < steps; ++i) REQUIRE(doc.undo());
    CHECK(saved(doc) == before);
    CHECK_FALSE(doc.modified());
    for (std::size_t i = 0; i < steps; ++i) REQUIRE(doc.redo());
    CHECK(saved(doc) == after);
    // And the redone face still poses.
    ParameterValues v(doc.face().profile);
    CHECK_NOTHROW(pose(doc.face(), v));
}

ControlPoint pointAt(PointKind kind, Point p) {
    ControlPoint c;
    c.kind = kind;
    c.rest = p;
    return c;
}

ComponentPtr square(const std::string& id) {
    ComponentPtr c = test::plugins().create("chartoon.polygon");
    c->id = id;
    for (Point p : {Point{10, 10}, Point{30, 10}, Point{30, 30}}) c->points.push_back(pointAt(PointKind::Frozen, p));
    return c;
}

} // namespace

TEST_CASE("component commands undo and redo exactly") {
    const auto& reg = test::plugins();
    checkUndoRedo("default.ctface", "add", [](Document& d) { addComponent(d, square("sq")); });
    checkUndoRedo("default.ctface", "add with a taken id", [](Document& d) { CHECK(addComponent(d, square("nose")) == "nose-2"); });
    checkUndoRedo("default.ctface", "delete", [](Document& d) { removeComponents(d, {"nose", "flower"}); });
    checkUndoRedo("round.ctface", "delete inside a composite", [](Document& d) { removeComponents(d, {"left.pupil"}); });
    checkUndoRedo("default.ctface", "move", [](Document& d) { moveComponents(d, {"mouth", "mouth.inside"}, {5, -3}); });
    checkUndoRedo("round.ctface", "move a part inside a flipped composite", [](Document& d) { moveComponents(d, {"right.iris"}, {4, 0}); });
    checkUndoRedo("default.ctface", "scale", [](Document& d) { scaleComponents(d, {"nose"}, 1.5, 1.2, {200, 300}); });
    checkUndoRedo("default.ctface", "flip", [](Document& d) { flipComponents(d, {"brow.left"}, true); });
    checkUndoRedo("round.ctface", "flip a composite", [](Document& d) { flipComponents(d, {"mouth"}, false); });
    checkUndoRedo("default.ctface", "layer", [](Document& d) { setLayer(d, {"flower"}, Layer{Layer::Kind::Foreground, 9}); });
    checkUndoRedo("default.ctface", "raise", [](Document& d) { raiseComponent(d, "cheek.left", 2); });
    checkUndoRedo("default.ctface", "style", [](Document& d) { setProperty(d, "head", "fill", "#ff0000"); });
    checkUndoRedo("default.ctface", "behaviours", [](Document& d) {
        Behaviours b = d.face().find("nose")->behaviours;
        b.translateY = Drive{"mouth.open", 0, 5};
        setBehaviours(d, "nose", b);
    });
    checkUndoRedo("round.ctface", "re-bind a skeleton", [](Document& d) {
        movePoint(d, "left.brow", 1, {5, -8}); // rest pose edited: the binding stays as it was …
        d.history().breakMerge();
        runAction(d, "left.brow", "rebind"); // … until re-bound (the type's own operation)
    });
    checkUndoRedo("default.ctface", "group", [&](Document& d) { CHECK(group(d, {"eye.left.white", "pupil.left"}, "eye", reg) == "eye"); });
    checkUndoRedo("round.ctface", "ungroup", [](Document& d) { CHECK(ungroup(d, "right.eye").size() == 4); });
    checkUndoRedo("default.ctface", "paste", [&](Document& d) { pasteComponents(d, copyComponents(d, {"nose"}), {10, 0}, reg); });
    checkUndoRedo("default.ctface", "duplicate", [&](Document& d) { CHECK(duplicateComponents(d, {"mouth", "mouth.inside"}, {0, 40}, reg).size() == 2); });
    checkUndoRedo("default.ctface", "cut", [&](Document& d) {
        std::string clip;
        cutComponents(d, {"flower"}, clip);
        CHECK_THAT(clip, Catch::Contains("chartoon.image"));
    });
    checkUndoRedo("default.ctface", "insert a part", [&](Document& d) {
        insertPart(d, loadPart(fs::path(CHARTOON_SOURCE_DIR) / "repertoire/features/brow-edge.ctpart", reg), {{200, 150}, 1, 0, "extra.", "", {}}, reg);
    });
}

TEST_CASE("point commands undo and redo exactly") {
    checkUndoRedo("default.ctface", "add a point", [](Document& d) { addPoint(d, "nose", 2, pointAt(PointKind::Fixed, {200, 330})); });
    checkUndoRedo("default.ctface", "move a point", [](Document& d) { movePoint(d, "brow.left", 2, {176, 190}); });
    checkUndoRedo("default.ctface", "delete a point", [](Document& d) { deletePoint(d, "hair", 5); });
    checkUndoRedo("default.ctface", "make a point a master", [](Document& d) { setPointKind(d, "nose", 2, PointKind::Master); });
    checkUndoRedo("default.ctface", "make a point a slave", [](Document& d) { setPointKind(d, "mouth", 1, PointKind::Slave, "corner.left"); });
    checkUndoRedo("default.ctface", "set a range", [](Document& d) {
        setPointKind(d, "nose", 2, PointKind::Master);
        setPointDrive(d, "nose", 2, 'y', Drive{"mouth.open", 326, 336});
    });
    checkUndoRedo("default.ctface", "remove a range", [](Document& d) { setPointDrive(d, "brow.left", 2, 'y', Drive{}); });
    checkUndoRedo("default.ctface", "granularity", [](Document& d) { setPointGranularity(d, "mouth", 0, 2); });
    checkUndoRedo("default.ctface", "label", [](Document& d) { setPointLabel(d, "mouth", 0, "corner"); });
    checkUndoRedo("default.ctface", "point id", [](Document& d) {
        setPointId(d, "mouth", 6, "jaw");
        CHECK(d.face().find("mouth")->points[5].master == "jaw"); // its slaves follow
    });
    checkUndoRedo("default.ctface", "spline on", [](Document& d) { setSegmentFlag(d, "shirt", "", 1, SegmentFlag::Smooth, true); });
    checkUndoRedo("default.ctface", "spline off", [](Document& d) { setSegmentFlag(d, "hair", "", 3, SegmentFlag::Smooth, false); });
    checkUndoRedo("default.ctface", "invisible on", [](Document& d) { setSegmentFlag(d, "neck", "", 2, SegmentFlag::Invisible, true); });
}

TEST_CASE("parameter commands undo and redo exactly") {
    checkUndoRedo("default.ctface", "add", [](Document& d) { addParameter(d, {"nose.wiggle", "Wiggle", "nose", -1, 0, 1, 0}); });
    checkUndoRedo("default.ctface", "remove", [](Document& d) {
        removeComponents(d, {"cheek.left", "cheek.right"}); // the only users of cheeks.blush
        removeParameter(d, "cheeks.blush");
        CHECK_FALSE(d.face().profile.find("cheeks.blush"));
    });
    checkUndoRedo("default.ctface", "rename", [](Document& d) {
        renameParameter(d, "gaze.x", "look.x");
        CHECK(d.face().find("pupil.left")->behaviours.translateX.parameter == "look.x");
        CHECK_FALSE(d.face().profile.find("gaze.x"));
    });
    checkUndoRedo("round.ctface", "rename inside composites", [](Document& d) {
        renameParameter(d, "left.eye.open", "left.lid");
        CHECK(d.face().find("left.white")->points[2].y.parameter == "left.lid");
    });
    checkUndoRedo("default.ctface", "range", [](Document& d) { setParameterRange(d, "mouth.smile", -2, 0, 2, 0.5); });
    checkUndoRedo("default.ctface", "label and group", [](Document& d) { setParameterInfo(d, "mouth.smile", "Grin", "lips"); });
}

TEST_CASE("a refused command changes nothing and adds no step") {
    Document doc = openRepertoire("default.ctface");
    const std::string before = saved(doc);
    // The lower lip is the master of two slaves; making it frozen would orphan them.
    CHECK_THROWS_WITH(setPointKind(doc, "mouth", 6, PointKind::Frozen), Catch::Contains("its master 'lower' is a frozen point"));
    CHECK_THROWS_WITH(removeParameter(doc, "gaze.y"), Catch::Contains("still used by pupil.left, pupil.right"));
    CHECK_THROWS_WITH(setPointDrive(doc, "brow.left", 2, 'y', Drive{"brow.left.inner", 100, 120}), Catch::Contains("does not contain its rest value"));
    CHECK_THROWS_WITH(setLayer(doc, {"brow.left"}, Layer{Layer::Kind::Background, 0}), Catch::Contains("animated but sits in background layer bg0"));
    CHECK_THROWS_WITH(setProperty(doc, "head", "fill", "purple-ish"), Catch::Contains("not a valid fill"));
    CHECK_THROWS_WITH(moveComponents(doc, {"no-such"}, {1, 1}), Catch::Contains("no component 'no-such'"));
    CHECK_THROWS_WITH(renameParameter(doc, "gaze.x", "gaze.y"), Catch::Contains("already exists"));
    CHECK(saved(doc) == before);
    CHECK_FALSE(doc.history().canUndo());
    CHECK_FALSE(doc.modified());
}

TEST_CASE("the steps of one drag merge into one undo step") {
    Document doc = openRepertoire("default.ctface");
    const std::string before = saved(doc);
    for (int i = 1; i <= 5; ++i) movePoint(doc, "brow.left", 0, {108.0 + i, 200}, "drag brow.left/0");
    CHECK(doc.history().undoCount() == 1);
    CHECK(doc.face().find("brow.left")->points[0].rest == Point{113, 200});
    doc.history().breakMerge(); // the mouse was released
    movePoint(doc, "brow.left", 0, {120, 200}, "drag brow.left/0");
    CHECK(doc.history().undoCount() == 2);
    doc.undo();
    CHECK(doc.face().find("brow.left")->points[0].rest == Point{113, 200});
    doc.undo();
    CHECK(saved(doc) == before);
    // A different gesture does not merge either.
    moveComponents(doc, {"nose"}, {1, 0}, "drag nose");
    moveComponents(doc, {"head"}, {1, 0}, "drag head");
    CHECK(doc.history().undoCount() == 2);
}

TEST_CASE("saving clears the modified mark, undo past the save sets it again") {
    Document doc = openRepertoire("default.ctface");
    auto file = test::outputDir() / "doc-save.ctface";
    moveComponents(doc, {"nose"}, {3, 0});
    doc.saveAs(file);
    CHECK_FALSE(doc.modified());
    doc.undo();
    CHECK(doc.modified());
    doc.redo();
    CHECK_FALSE(doc.modified());
    Document again = Document::open(file, test::plugins());
    CHECK(saved(again) == saved(doc));
}

TEST_CASE("a click selects the outermost composite, a second click reaches the part inside") {
    Document doc = openRepertoire("round.ctface");
    ParameterValues v(doc.face().profile);
    Pose p = pose(doc.face(), v);
    std::string hit = hitTest(p, {255, 237}, 1); // the right pupil
    CHECK(hit == "right.pupil");
    Selection s;
    s.click(doc.face(), hit, false);
    CHECK(s.ids() == std::vector<std::string>{"right.eye"});
    s.click(doc.face(), hit, false);
    CHECK(s.ids() == std::vector<std::string>{"right.pupil"});
    CHECK(hitTest(p, {5, 5}, 1).empty());
    removeComponents(doc, {"right.eye"});
    s.prune(doc.face());
    CHECK(s.empty());
}

TEST_CASE("a skeleton's body point is shaped in place and bound anew, the rest of the binding stays") {
    Document doc = openRepertoire("round.ctface");
    const std::string before = saved(doc);
    auto bodyOf = [&] {
        ParameterValues v(doc.face().profile);
        return pose(doc.face(), v).find("left.brow")->pointSets.at(0);
    };
    const PosedPointSet original = bodyOf();
    // Body point 2 (above the arch) goes up by 3, to (0, -14) in the brow's frame.
    moveListPoint(doc, "left.brow", "body", 2, {0, -14}, "drag body");
    const PosedPointSet set = bodyOf();
    // It sits where it was put (placed by the composite: scale 1.1 about (143, 180)).
    CHECK(set.points.at(2).x == Approx(143).margin(1e-9));
    CHECK(set.points.at(2).y == Approx(180 - 14 * 1.1).margin(1e-9));
    // It was bound anew (to the arch's master, its nearest skeleton point), the others not.
    CHECK(set.bindings.at(2).kind == PointBinding::Kind::Point);
    CHECK(set.bindings.at(2).target == 1);
    CHECK(set.bindings.at(2).offset.y == Approx(-8));
    CHECK(set.bindings.at(3).offset == original.bindings.at(3).offset);
    CHECK(set.points.at(3) == original.points.at(3));
    // One undo step; undone exactly.
    REQUIRE(doc.undo());
    CHECK(saved(doc) == before);
    CHECK_THROWS_WITH(moveListPoint(doc, "left.eye", "body", 0, {0, 0}), Catch::Contains("has no body points to edit"));
}

TEST_CASE("a point added to or deleted from a skeleton re-binds its body, the body's segments stay") {
    Document doc = openRepertoire("round.ctface");
    const std::string smooth = *doc.face().find("left.brow")->property("smooth");
    ControlPoint extra;
    extra.kind = PointKind::Fixed;
    extra.rest = {17, -2};
    addPoint(doc, "left.brow", 2, extra);
    const Component& brow = *doc.face().find("left.brow");
    CHECK(brow.points.size() == 4);
    CHECK(*brow.property("smooth") == smooth);
    CHECK(doc.history().undoDescription() == "Add a fixed point to left.brow");
    ParameterValues v(doc.face().profile);
    const Pose posed = pose(doc.face(), v);
    for (const auto& b : posed.find("left.brow")->pointSets.at(0).bindings) CHECK(b.target < 4); // every binding names a point that exists
    deletePoint(doc, "left.brow", 0);
    CHECK(doc.face().find("left.brow")->points.size() == 3);
    CHECK(*doc.face().find("left.brow")->property("smooth") == smooth);
    doc.undo();
    doc.undo();
    CHECK(doc.face().find("left.brow")->points.size() == 3);
    CHECK(doc.face().find("left.brow")->points[0].id == "joint");
}
