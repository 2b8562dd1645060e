// The contracts between the host and component types (docs/architecture.md, "Contracts
// between host and plugins"): typed capabilities instead of property keys, registered
// structs that carry their size, guarded calls, and change sets from every commit. Expected
// values are worked out by hand from the definitions in docs/.
#include "test_support.hpp"

#include <chartoon/contour.hpp>
#include <chartoon/core/commands.hpp>
#include <chartoon/core/commit.hpp>
#include <chartoon/core/document.hpp>
#include <chartoon/error.hpp>
#include <chartoon/face_io.hpp>
#include <chartoon/plugin_loader.hpp>
#include <chartoon/pose.hpp>
#include <chartoon/xml.hpp>

#include <catch2/catch.hpp>

using namespace chartoon;
using namespace chartoon::core;
namespace fs = std::filesystem;

namespace {

Document openRepertoire(const char* name) {
    return Document::open(fs::path(CHARTOON_SOURCE_DIR) / "repertoire/faces" / name, test::plugins());
}

std::string saved(const Document& d) { return writeXmlText(faceToXml(d.face(), CHARTOON_SOURCE_DIR)); }

IndexRanges ranges(const char* text) { return *IndexRanges::parse(text); }

// The first-party plugins and the test-only ones (faulty, star, …) in one registry.
const Registry& withTestPlugins() {
    static Registry r = [] {
        Registry reg;
        loadPlugins(reg, defaultPluginDirectories());
        loadPlugins(reg, {CHARTOON_BAD_PLUGIN_DIR});
        return reg;
    }();
    return r;
}

ControlPoint frozen(Point p) {
    ControlPoint c;
    c.kind = PointKind::Frozen;
    c.rest = p;
    return c;
}

} // namespace

TEST_CASE("segment flags stay on their segments when points come and go") {
    // An open list of 4 points has segments 0 (0–1), 1 (1–2), 2 (2–3).
    // A point inserted at 2 splits segment 1: both halves (1 and 2) keep its flag; old 2 is 3.
    CHECK(flagsAfterInsert(ranges("1"), 2, 5, false) == ranges("1-2"));
    CHECK(flagsAfterInsert(ranges("2"), 2, 5, false) == ranges("3"));
    CHECK(flagsAfterInsert(ranges("0"), 0, 5, false) == ranges("1")); // a new first point: a new, plain segment 0
    CHECK(flagsAfterInsert(ranges("2"), 4, 5, false) == ranges("2")); // appended: a new, plain last segment
    // A closed list of 4 points also has segment 3 (3–0). Inserting at 0 splits it into 4 (old 3 → new 0) and 0 (new 0 → old 0).
    CHECK(flagsAfterInsert(ranges("3"), 0, 5, true) == ranges("0,4"));
    CHECK(flagsAfterInsert(ranges("3"), 4, 5, true) == ranges("3-4")); // appended between the last and the first
    // Removing point 2 of 5 (open: segments 0–3) merges segments 1 and 2 into 1; old 3 is 2.
    CHECK(flagsAfterRemove(ranges("2"), 2, 4, false) == ranges("1"));
    CHECK(flagsAfterRemove(ranges("3"), 2, 4, false) == ranges("2"));
    CHECK(flagsAfterRemove(ranges("0"), 0, 4, false) == ranges(""));  // the end segment goes with its point
    CHECK(flagsAfterRemove(ranges("3"), 4, 4, false) == ranges(""));
    // Closed, 5 points (segments 0–4): removing point 0 merges 4 (4–0) and 0 (0–1) into the closing segment 3.
    CHECK(flagsAfterRemove(ranges("0"), 0, 4, true) == ranges("3"));
    CHECK(flagsAfterRemove(ranges("1"), 0, 4, true) == ranges("0"));
}

TEST_CASE("types keep their own point lists and segments: no keys known to the host") {
    Document doc = openRepertoire("default.ctface");
    // The nose (a polygon of 4 points) has smooth 1-2 and invisible 3; a point inserted at 2
    // splits segment 1 (smooth on both halves), and 2, 3 move up to 3, 4.
    addPoint(doc, "nose", 2, frozen({190, 330}));
    const Component& nose = *doc.face().find("nose");
    CHECK(*nose.property("smooth") == "1-3");
    CHECK(*nose.property("invisible") == "4");
    CHECK(nose.segmentFlag("", 4, SegmentFlag::Invisible));
    deletePoint(doc, "nose", 2);
    CHECK(*doc.face().find("nose")->property("smooth") == "1-2");
    CHECK(*doc.face().find("nose")->property("invisible") == "3");
    // Types without segments say so, and the command refuses with a reason.
    const Component& ellipse = *doc.face().find("head");
    CHECK_FALSE(ellipse.hasSegments(""));
    const std::string before = saved(doc);
    CHECK_THROWS_WITH(setSegmentFlag(doc, "head", "", 0, SegmentFlag::Smooth, true),
                      Catch::Contains("component 'head' (Ellipse) has no segments"));
    CHECK_THROWS_WITH(setSegmentFlag(doc, "nose", "", 9, SegmentFlag::Smooth, true), Catch::Contains("has no segment 9 (it has 4)"));
    CHECK(saved(doc) == before);
}

TEST_CASE("a skeleton's own segments are its drawing's, its body's are the body's") {
    Document doc = openRepertoire("round.ctface");
    const Component& brow = *doc.face().find("left.brow");
    const std::string bodySmooth = *brow.property("smooth");
    REQUIRE(brow.hasSegments(""));
    REQUIRE(brow.hasSegments("body"));
    // "Hide the segment after" skeleton point 0: the skeleton's segment 0, not the body's.
    setSegmentFlag(doc, "left.brow", "", 0, SegmentFlag::Invisible, true);
    const Component& after = *doc.face().find("left.brow");
    CHECK(after.segmentFlag("", 0, SegmentFlag::Invisible));
    CHECK_FALSE(after.segmentFlag("body", 0, SegmentFlag::Invisible));
    CHECK(*after.property("smooth") == bodySmooth);
    CHECK(*after.property("invisible") == "");
    // It is kept in the file, on the skeleton's drawing.
    const std::string text = saved(doc);
    CHECK_THAT(text, Catch::Contains("<skeleton-drawing show=\"never\" invisible=\"0\""));
    XmlDocument x = readXmlText(text, "round.ctface");
    Face reread = readFace(x, test::plugins(), fs::path(CHARTOON_SOURCE_DIR) / "repertoire/faces");
    CHECK(reread.find("left.brow")->segmentFlag("", 0, SegmentFlag::Invisible));
    // The body's segments through their own list.
    setSegmentFlag(doc, "left.brow", "body", 1, SegmentFlag::Invisible, true);
    CHECK(*doc.face().find("left.brow")->property("invisible") == "1");
}

TEST_CASE("a body point added to or removed from a skeleton keeps the binding of the others") {
    Document doc = openRepertoire("round.ctface");
    const auto* body = doc.face().find("left.brow")->editablePoints("body");
    REQUIRE(body);
    const std::size_t n = body->size();
    ControlPoint extra;
    extra.kind = PointKind::Fixed;
    extra.rest = (*body)[0].rest;
    addListPoint(doc, "left.brow", "body", 1, extra);
    const Component& brow = *doc.face().find("left.brow");
    CHECK(brow.editablePoints("body")->size() == n + 1);
    // Posed at neutral, every body point is where it rests (the binding is exact).
    ParameterValues v(doc.face().profile);
    const Pose p = pose(doc.face(), v);
    const auto& set = p.find("left.brow")->pointSets.at(0);
    REQUIRE(set.points.size() == n + 1);
    const Affine& t = p.find("left.brow")->transform;
    for (std::size_t i = 0; i <= n; ++i) {
        const Point expected = t.apply((*brow.editablePoints("body"))[i].rest);
        CHECK(set.points[i].x == Approx(expected.x).margin(1e-9));
        CHECK(set.points[i].y == Approx(expected.y).margin(1e-9));
    }
    deleteListPoint(doc, "left.brow", "body", 1);
    CHECK(doc.face().find("left.brow")->editablePoints("body")->size() == n);
    CHECK_THROWS_WITH(addListPoint(doc, "head", "body", 0, extra), Catch::Contains("component 'head' has no body points"));
}

TEST_CASE("each type gives its own default shape, or says why it has none") {
    const Registry& r = withTestPlugins();
    for (const char* id : {"chartoon.polygon", "chartoon.polyline", "chartoon.ellipse", "chartoon.point-skeleton", "chartoon.edge-skeleton"}) {
        INFO(id);
        ComponentPtr c = r.create(id);
        c->id = "new";
        CHECK(c->placeDefault({100, 50}, 60).empty());
        Face f;
        f.width = f.height = 400;
        f.add(c);
        CHECK_NOTHROW(f.bind()); // its own check accepts it
        // Centred where asked: the middle of what is drawn, left to right.
        ParameterValues v(f.profile);
        const Bounds b = pose(f, v).find("new")->bounds();
        CHECK((b.minX + b.maxX) / 2 == Approx(100).margin(1));
    }
    // The polygon: a 60 × 40 rectangle about the centre, corner by corner.
    ComponentPtr poly = r.create("chartoon.polygon");
    poly->placeDefault({100, 50}, 60);
    REQUIRE(poly->points.size() == 4);
    CHECK(poly->points[0].rest == Point{70, 30});
    CHECK(poly->points[2].rest == Point{130, 70});
    // The ellipse: centre, a 30-unit radius along x, a 20-unit one up.
    ComponentPtr e = r.create("chartoon.ellipse");
    e->placeDefault({100, 50}, 60);
    CHECK(e->points[1].rest == Point{130, 50});
    CHECK(e->points[2].rest == Point{100, 30});
    // Refusals carry their reason.
    CHECK_THAT(r.create("chartoon.composite")->placeDefault({0, 0}, 60), Catch::Contains("made by grouping components"));
    CHECK_THAT(r.create("chartoon.image")->placeDefault({0, 0}, 60), Catch::Contains("needs its picture file first"));
    // A third-party type whose factory makes no points gets the base's answer, not a rectangle.
    CHECK_THAT(r.create("test.star")->placeDefault({0, 0}, 60), Catch::Contains("the Star type offers no shape to start from"));
    // The image, given its file, keeps the picture's proportions (flower.png is square): 60 × 60.
    ComponentPtr img = r.create("chartoon.image");
    const ComponentType& it = img->type();
    REQUIRE(it.fileProperty == "src");
    REQUIRE(img->setProperty(it.fileProperty, (fs::path(CHARTOON_SOURCE_DIR) / "repertoire/images/flower.png").string()));
    CHECK(img->placeDefault({100, 100}, 60).empty());
    CHECK(img->points[0].rest == Point{70, 70});
    CHECK(img->points[1].rest == Point{130, 130});
}

TEST_CASE("the host groups through the registry, which fails cleanly without a grouping type") {
    Registry bare;
    CHECK_THROWS_WITH(bare.createGroup(), Catch::Contains("no loaded plugin provides a component type that groups components"));
    const Registry& r = test::plugins();
    ComponentPtr g = r.createGroup();
    CHECK(g->type().groupsComponents);
    CHECK(g->mutableChildren() != nullptr);
    // Grouping without one is refused with that reason and changes nothing.
    Document doc = openRepertoire("default.ctface");
    const std::string before = saved(doc);
    CHECK_THROWS_WITH(group(doc, {"nose"}, "g", bare), Catch::Contains("groups components"));
    CHECK(saved(doc) == before);
}

TEST_CASE("registered structs carry their size, and a size this host cannot read is refused") {
    Registry r;
    ComponentType t;
    t.id = "x";
    t.create = [] { return static_cast<Component*>(nullptr); };
    CHECK(t.structSize == sizeof(ComponentType));
    t.structSize = 16;
    CHECK_THROWS_WITH(r.addComponentType(t), Catch::Contains("was registered with a 16-byte component type struct"));
    OperatorType op;
    op.id = "y";
    op.run = [](Animation&, const OperatorCall&) {};
    op.structSize = 4;
    CHECK_THROWS_WITH(r.addOperator(op), Catch::Contains("operator 'y' was registered with a 4-byte operator struct"));
    CHECK(r.componentTypes().empty());
    CHECK(r.operatorTypes().empty());
}

TEST_CASE("what a plugin throws reaches the host as an error naming the type and the plugin") {
    const Registry& r = withTestPlugins();
    REQUIRE(r.componentType("test.faulty"));
    ComponentPtr c = r.create("test.faulty");
    c->id = "f";
    c->points = {frozen({1, 1})};
    Face f;
    f.width = f.height = 100;
    f.add(c);
    f.bind();
    ParameterValues v(f.profile);
    const std::string who = "component type 'test.faulty' (plugin 'test.faulty') failed while ";
    CHECK_THROWS_WITH(pose(f, v), who + "posing 'f': boom in pose");
    CHECK_THROWS_WITH(faceToXml(f, "."), who + "saving 'f': boom in save");
    // Through the editing core: refused, and the document is as it was.
    Document doc(std::move(f));
    CHECK_THROWS_WITH(setProperty(doc, "f", "fill", "#ff0000"), who + "setting a property of 'f': boom in setProperty");
    CHECK_THROWS_WITH(runAction(doc, "f", "explode"), who + "running 'explode' on 'f' (with an exception that is not a std::exception)");
    CHECK(doc.history().undoCount() == 0);
    CHECK(doc.face().find("f")->style.fill == Style{}.fill);
    setProperty(doc, "f", "break-copy", "yes");
    CHECK_THROWS_WITH(moveComponents(doc, {"f"}, {1, 0}), Catch::Contains(who + "copying 'f'"));
    CHECK(doc.history().undoCount() == 1);
}

TEST_CASE("every commit hands its change set to the listeners, and undo hands the reverse") {
    Document doc = openRepertoire("default.ctface");
    std::vector<ChangeSet> heard;
    doc.listen([&](const ChangeSet& c) { heard.push_back(c); });
    movePoint(doc, "nose", 0, {201, 272});
    REQUIRE(heard.size() == 1);
    CHECK(heard[0].modified == std::set<std::string>{"nose"});
    CHECK(heard[0].aspects == std::set<std::string>{"points"});
    CHECK_FALSE(heard[0].structure());
    setProperty(doc, "nose", "fill", "#ff0000");
    CHECK(heard.back().aspects == std::set<std::string>{"style"});
    setProperty(doc, "nose", "smooth", "0-3");
    CHECK(heard.back().aspects == std::set<std::string>{"smooth"});
    addParameter(doc, {"nose.wiggle", "Wiggle", "nose", -1, 0, 1, 0});
    CHECK(heard.back().profile);
    CHECK(heard.back().modified.empty());
    const std::string g = group(doc, {"cheek.left", "cheek.right"}, "cheeks", test::plugins());
    CHECK(heard.back().added == std::set<std::string>{"cheeks"});
    CHECK(heard.back().removed.empty()); // the cheeks are still there, inside
    CHECK(heard.back().structure());
    REQUIRE(doc.undo());
    CHECK(heard.back().removed == std::set<std::string>{"cheeks"});
    REQUIRE(doc.redo());
    CHECK(heard.back().added == std::set<std::string>{"cheeks"});
    removeComponents(doc, {"flower"});
    CHECK(heard.back().removed == std::set<std::string>{"flower"});
    CHECK(heard.size() == 8);
}

TEST_CASE("commands made inside a commit are one undo step and one change set") {
    Document doc = openRepertoire("default.ctface");
    const std::string before = saved(doc);
    int heard = 0;
    ChangeSet last;
    doc.listen([&](const ChangeSet& c) {
        ++heard;
        last = c;
    });
    {
        Commit gesture(doc);
        addParameter(doc, {"nose.up", "Nose up", "nose", -1, 0, 1, 0});
        setPointKind(doc, "nose", 0, PointKind::Master);
        setPointDrive(doc, "nose", 0, 'y', Drive{"nose.up", 262, 282});
        CHECK(heard == 0); // nothing is told until the gesture is done
        gesture.push("Make the nose tip a master");
    }
    CHECK(heard == 1);
    CHECK(last.profile);
    CHECK(last.modified == std::set<std::string>{"nose"});
    CHECK(doc.history().undoCount() == 1);
    CHECK(doc.history().undoDescription() == "Make the nose tip a master");
    REQUIRE(doc.undo());
    CHECK(saved(doc) == before);
    // A gesture that fails half-way leaves nothing.
    {
        Commit gesture(doc);
        addParameter(doc, {"nose.up", "Nose up", "nose", -1, 0, 1, 0});
        CHECK_THROWS(setPointDrive(doc, "nose", 0, 'y', Drive{"nose.up", 262, 282})); // not a master
    }
    CHECK(saved(doc) == before);
    CHECK(doc.history().undoCount() == 0);
    // makeMaster is such a gesture: a new parameter, the kind and the range in one step.
    MasterSetup m;
    m.create = Parameter{"nose.up", "Nose up", "nose", -1, 0, 1, 0};
    m.parameter = "nose.up";
    m.axis = 'y';
    m.atMin = 262;
    m.atMax = 282;
    makeMaster(doc, "nose", 0, m);
    CHECK(doc.history().undoCount() == 1);
    const ControlPoint& tip = doc.face().find("nose")->points[0];
    CHECK(tip.kind == PointKind::Master);
    CHECK(tip.y == Drive{"nose.up", 262, 282});
    CHECK(doc.face().profile.find("nose.up"));
}

TEST_CASE("a component is renamed with every reference to it, in one undoable step") {
    Document doc = openRepertoire("round.ctface");
    const std::string before = saved(doc);
    renameComponent(doc, "left.white", "left.eyeball");
    CHECK_FALSE(doc.face().find("left.white"));
    REQUIRE(doc.face().find("left.eyeball"));
    // The lid's slaves named "left.white/lid": they follow.
    bool follows = false;
    for (const auto& p : doc.face().find("left.lid")->points) {
        CHECK(p.master != "left.white/lid");
        follows = follows || p.master == "left.eyeball/lid";
    }
    CHECK(follows);
    CHECK(doc.history().undoDescription() == "Rename left.white to left.eyeball");
    CHECK_THROWS_WITH(renameComponent(doc, "left.eyeball", "left.lid"), "the face already has a component 'left.lid'");
    CHECK_THROWS_WITH(renameComponent(doc, "left.eyeball", "a/b"), Catch::Contains("cannot contain '/'"));
    CHECK_THROWS_WITH(renameComponent(doc, "left.eyeball", ""), "a component needs an id");
    REQUIRE(doc.undo());
    CHECK(saved(doc) == before);
}

TEST_CASE("ungrouping puts each part back in its layer and its place in the drawing order") {
    Document doc = openRepertoire("default.ctface");
    auto order = [&] {
        std::vector<std::string> ids;
        for (const auto& c : doc.face().components()) ids.push_back(c->id + "@" + c->layer.toString());
        return ids;
    };
    const auto before = order();
    // The nose (fg0) and a pupil (fg1) with other components between them.
    const std::string g = group(doc, {"nose", "pupil.left"}, "g", test::plugins());
    CHECK(doc.face().find(g)->layer.toString() == "fg0");
    ungroup(doc, g);
    CHECK(order() == before);
}

TEST_CASE("moving and scaling a component without a scale behaviour leaves its anchor alone") {
    Document doc = openRepertoire("default.ctface");
    moveComponents(doc, {"head"}, {-400, -1000});
    scaleComponents(doc, {"head"}, 2, 2, {10, 10});
    CHECK(doc.face().find("head")->behaviours.scaleAnchor == Point{});
    CHECK_THAT(writeXmlText(componentToXml(*doc.face().find("head"), ".")), !Catch::Contains("<anchor"));
    // With a scale behaviour the anchor moves with the shape: (0,0) → −400,−1000 → about
    // (10,10) ×2: (10 + 2·(−410), 10 + 2·(−1010)) = (−810, −2010).
    Behaviours b;
    b.scaleX = Drive{"mouth.open", 0.5, 1.5};
    setBehaviours(doc, "nose", b);
    moveComponents(doc, {"nose"}, {-400, -1000});
    scaleComponents(doc, {"nose"}, 2, 2, {10, 10});
    CHECK(doc.face().find("nose")->behaviours.scaleAnchor == Point{-810, -2010});
}

TEST_CASE("the host refuses what an importer hands back unfit: NaN, infinities, knots out of order, ragged or no frames, no rate") {
    const fs::path file = test::outputDir() / "handed.bad";
    test::writeFile(file, "anything\n");
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    auto frames = [](double fps, std::vector<std::vector<double>> rows) {
        ImportedData d;
        MovieScript m;
        m.fps = fps;
        m.columns = {"a", "b"};
        m.rows = std::move(rows);
        d.frames = std::move(m);
        return d;
    };
    auto knots = [](std::vector<Knot> k) {
        ImportedData d;
        d.animation.channel("x").knots = std::move(k);
        return d;
    };
    ImportedData badLabel;
    badLabel.labels.push_back({"words", {{1, 0.5, "backwards"}}});
    ImportedData badRate = knots({{0, 1}});
    badRate.rate = nan;
    const std::vector<std::pair<ImportedData, std::string>> cases = {
        {frames(25, {{0, 1}, {nan, 1}}), "nothing can play — frame 1 gives a the value NaN"},
        {frames(25, {{0, inf}}), "frame 0 gives b the value infinity"},
        {frames(25, {{0, 1}, {0}}), "frame 1 has 1 values for 2 columns"},
        {frames(25, {}), "— no frames: refused"},
        {frames(0, {{0, 1}}), "a frame rate of 0"},
        {frames(nan, {{0, 1}}), "a frame rate of NaN"},
        {knots({{0, 1}, {0.5, nan}}), "channel x has the value NaN at 0.5 s"},
        {knots({{nan, 1}}), "channel x has a knot at NaN s"},
        {knots({{-1, 1}}), "channel x has a knot at -1 s"},
        {knots({{1, 1}, {0.5, 2}}), "channel x's knots are out of order (0.5 s after 1 s)"},
        {badLabel, "label track words has a label 'backwards' from 1 to 0.5 s"},
        {badRate, "a rate of NaN"},
    };
    for (const auto& [data, message] : cases) {
        INFO(message);
        Registry r;
        ImporterType t;
        t.id = "test.bad";
        t.pluginId = "org.example.careless";
        t.extensions = {".bad"};
        t.read = [d = data](const fs::path&, Diagnostics*) { return d; };
        r.addImporter(t);
        try {
            (void)r.importFile(file);
            FAIL("accepted");
        } catch (const Error& e) {
            CHECK_THAT(e.what(), Catch::Contains("handed.bad") && Catch::Contains("importer 'test.bad' (plugin 'org.example.careless')") &&
                                     Catch::Contains(message));
        }
    }
    // Sound data passes: frames, knots (a step is two knots at one time), point labels.
    Registry r;
    ImporterType t;
    t.id = "test.good";
    t.extensions = {".bad"};
    t.read = [](const fs::path&, Diagnostics*) {
        ImportedData d = ImportedData{};
        d.animation.channel("x").knots = {{0, 0}, {1, 0}, {1, 1}};
        d.labels.push_back({"words", {{0.5, 0.5, "now"}}});
        return d;
    };
    r.addImporter(t);
    CHECK(r.importFile(file).animation.find("x")->knots.size() == 3);
}

TEST_CASE("importers are registered like any plugin kind and found by extension, then by content") {
    Registry r;
    ImporterType t;
    t.id = "test.tsv";
    t.extensions = {".TSV"};
    t.read = [](const fs::path&, Diagnostics*) {
        ImportedData d;
        d.animation.channel("x").insert({0, 1});
        return d;
    };
    ImporterType noDot = t;
    noDot.id = "test.nodot";
    noDot.extensions = {"tsv"};
    CHECK_THROWS_WITH(r.addImporter(noDot), Catch::Contains("an extension is written with its dot, like .csv, not 'tsv'"));
    ImporterType small = t;
    small.structSize = 12;
    CHECK_THROWS_WITH(r.addImporter(small), Catch::Contains("was registered with a 12-byte importer struct"));
    ImporterType noRead = t;
    noRead.read = nullptr;
    CHECK_THROWS_WITH(r.addImporter(noRead), Catch::Contains("has no read function"));
    r.addImporter(t);
    CHECK(r.importerType("test.tsv")->extensions == std::vector<std::string>{".tsv"}); // lower case
    CHECK_THROWS_WITH(r.addImporter(t), Catch::Contains("already registered"));
    // One that knows its files by their first bytes, whatever they are called.
    ImporterType marked;
    marked.id = "test.marked";
    marked.extensions = {".mk"};
    marked.sniff = [](const fs::path&, std::string_view head) { return head.rfind("MARK", 0) == 0; };
    marked.read = [](const fs::path&, Diagnostics*) -> ImportedData { throw std::runtime_error("boom"); };
    r.addImporter(marked);
    const fs::path dir = test::outputDir() / "importers";
    fs::create_directories(dir);
    test::writeFile(dir / "a.tsv", "x\n");
    test::writeFile(dir / "b.mk", "MARK 1\n");
    test::writeFile(dir / "c.txt", "MARK renamed\n");
    test::writeFile(dir / "d.mk", "not marked\n");
    test::writeFile(dir / "e.txt", "nothing\n");
    CHECK(r.importerFor(dir / "a.tsv") == r.importerType("test.tsv"));
    CHECK(r.importerFor(dir / "b.mk") == r.importerType("test.marked"));
    CHECK(r.importerFor(dir / "c.txt") == r.importerType("test.marked")); // by content
    CHECK(r.importerFor(dir / "d.mk") == r.importerType("test.marked"));  // named so, not recognised: it says why
    CHECK(r.importerFor(dir / "e.txt") == nullptr);
    CHECK(r.importFile(dir / "a.tsv").animation.find("x")->knots.size() == 1);
    CHECK_THROWS_WITH(r.importFile(dir / "e.txt"), Catch::Contains("no importer reads this file (`chartoon formats` lists them: .mk, .tsv)"));
    // What an importer throws comes back naming it.
    CHECK_THROWS_WITH(r.importFile(dir / "b.mk"), Catch::Contains("importer 'test.marked' (plugin '') failed: boom"));
}

TEST_CASE("the native formats are importers of a plugin: an animation as knots, a movie script as frames at its rate") {
    const Registry& r = test::plugins();
    const ImporterType* anim = r.importerType("chartoon.ctanim");
    const ImporterType* movie = r.importerType("chartoon.ctmovie");
    REQUIRE(anim);
    REQUIRE(movie);
    CHECK(anim->pluginId == "chartoon.formats-native");
    const fs::path dir = test::outputDir() / "importers";
    fs::create_directories(dir);
    test::writeFile(dir / "m.ctmovie", "# fps 30\nframe\ttime\tx\n0\t0\t0\n1\t0.0333\t0.5\n2\t0.0667\t1\n");
    ImportedData m = r.importFile(dir / "m.ctmovie");
    REQUIRE(m.frames);
    CHECK(m.nativeFps() == 30);
    CHECK(m.duration() == Approx(2.0 / 30));
    CHECK(m.channelNames() == std::vector<std::string>{"x"});
    // As knots: one per frame at i/30 s.
    const Animation a = m.toAnimation();
    REQUIRE(a.find("x"));
    CHECK(a.find("x")->valueAt(1.0 / 30, 0) == Approx(0.5));
    ImportedData k = r.importFile(fs::path(CHARTOON_SOURCE_DIR) / "repertoire/animations/default.ctanim");
    CHECK_FALSE(k.frames);
    CHECK(k.nativeFps() == 0);
    CHECK_FALSE(k.animation.channels.empty());
}
