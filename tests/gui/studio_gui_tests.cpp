// The studio in a real window on a virtual display, driven by simulated mouse and keys as a
// person would drive it: draw a polygon, give it a control point and a range, try it in
// Test Mode, undo, save and reopen; open every repertoire face; compare the editor's drawing
// with goldens.
#include <catch2/catch.hpp>

#include "layers_panel.hpp"
#include "master_dialog.hpp"
#include "main_frame.hpp"
#include "palette_panel.hpp"
#include "parameters_panel.hpp"
#include "properties_panel.hpp"
#include "score_panel.hpp"
#include "studio_gui_support.hpp"
#include "test_support.hpp"

#include <chartoon/core/commands.hpp>
#include <chartoon/face_io.hpp>
#include <chartoon/plugin_loader.hpp>
#include <chartoon/pose.hpp>
#include <chartoon/xml.hpp>

#include <wx/app.h>
#include <wx/config.h>
#include <wx/infobar.h>
#include <wx/image.h>
#include <wx/propgrid/propgrid.h>
#include <wx/radiobox.h>
#include <wx/spinctrl.h>
#include <wx/slider.h>
#include <wx/uiaction.h>
#include <wx/utils.h>

#include <array>
#include <chrono>
#include <cmath>
#include <thread>

using namespace chartoon;
using namespace chartoon::studio;
using namespace chartoon::studio::gui;
namespace fs = std::filesystem;


TEST_CASE("studio: draw a polygon, give it a control point with a range, try it, undo, save and reopen") {
    Studio s(blankFace());
    wxUIActionSimulator sim;
    FaceCanvas* canvas = s.frame->canvas();

    // Draw a polygon by clicking its corners, then press Enter.
    canvas->setTool(FaceCanvas::Tool::Polygon);
    const std::vector<Point> corners{{100, 100}, {300, 100}, {300, 300}, {100, 300}};
    for (Point p : corners) click(sim, s.screen(p));
    canvas->SetFocus();
    sim.Char(WXK_RETURN);
    settle(150);
    const Component* poly = s.state.document().face().find("polygon");
    REQUIRE(poly);
    REQUIRE(poly->points.size() == 4);
    for (std::size_t i = 0; i < 4; ++i) {
        CHECK(poly->points[i].rest.x == Approx(corners[i].x).margin(1.5));
        CHECK(poly->points[i].rest.y == Approx(corners[i].y).margin(1.5));
    }
    CHECK(s.state.selection().ids() == std::vector<std::string>{"polygon"});

    // A parameter, then the top-right corner becomes a master driven by it.
    REQUIRE(s.frame->parameters()->addParameter("corner.y"));
    settle();
    click(sim, s.screen(s.state.document().face().find("polygon")->points[1].rest));
    REQUIRE(s.state.selectedPoint());
    CHECK(s.state.selectedPoint()->index == 1);
    wxPropertyGrid* grid = s.frame->properties()->grid();
    grid->ChangePropertyValue("pt.kind", 0L); // master
    settle();
    grid->ChangePropertyValue("pt.y.param", 1L); // the first parameter: corner.y
    settle();
    const ControlPoint& master = s.state.document().face().find("polygon")->points[1];
    REQUIRE(master.kind == PointKind::Master);
    REQUIRE(master.y.parameter == "corner.y");
    const double restY = master.rest.y;
    CHECK(master.y.atMin == Approx(restY - 10)); // a default range round the rest value
    CHECK(master.y.atMax == Approx(restY + 10));

    // Drag the range's upper end (its green cross) further up: the range widens.
    s.state.selection().set({"polygon"});
    s.state.changed(Change::Selection);
    settle();
    dragTo(sim, s.screen({master.rest.x, restY + 10}), s.screen({master.rest.x, restY + 60}));
    const ControlPoint& widened = s.state.document().face().find("polygon")->points[1];
    CHECK(widened.y.atMax == Approx(restY + 60).margin(2));
    const std::string beforeTest = saved(s.state.document().face());

    // Test Mode: drag the corner down; the parameter follows, no further than the range.
    s.state.testMode = true;
    s.state.changed(Change::Values);
    settle();
    dragTo(sim, s.screen(widened.rest), s.screen({widened.rest.x, 450}));
    const double value = s.state.values().get("corner.y");
    CHECK(value == Approx(1));
    const Pose& posed = s.state.pose();
    CHECK(posed.find("polygon")->points[1].y == Approx(widened.y.atMax).margin(0.01));
    CHECK(s.frame->parameters()->slider("corner.y")->GetValue() == 1000);
    // Test Mode changes no document.
    CHECK(saved(s.state.document().face()) == beforeTest);
    s.state.testMode = false;

    // Undo the range drag with the keyboard: the range is back to ±10.
    canvas->SetFocus();
    sim.Char('z', wxMOD_CONTROL);
    settle(150);
    CHECK(s.state.document().face().find("polygon")->points[1].y.atMax == Approx(restY + 10));

    // Save, reopen, and the file is the same document.
    auto file = test::outputDir() / "gui-made.ctface";
    REQUIRE(s.frame->saveAs(file));
    CHECK_FALSE(s.state.document().modified());
    const std::string before = saved(s.state.document().face());
    REQUIRE(s.frame->open(file));
    CHECK(saved(s.state.document().face()) == before);
    CHECK(test::readFile(file).find("<y param=\"corner.y\" at-min=\"" + formatNumber(restY - 10) + "\" at-max=\"" +
                                    formatNumber(restY + 10) + "\"/>") != std::string::npos);
}

TEST_CASE("studio: every repertoire face opens and draws") {
    Studio s(blankFace());
    for (const auto& e : fs::directory_iterator(fs::path(CHARTOON_SOURCE_DIR) / "repertoire/faces")) {
        if (e.path().extension() != ".ctface") continue;
        INFO(e.path());
        REQUIRE(s.frame->open(e.path()));
        CHECK(s.frame->lastError().empty());
        settle(80);
        wxImage img = s.frame->canvas()->snapshot(200, 250);
        // Something of the face is drawn at its middle (not the grey round it).
        const unsigned char* px = img.GetData() + (125 * 200 + 100) * 3;
        CHECK_FALSE((px[0] == 0x7d && px[1] == 0x80 && px[2] == 0x86));
    }
    // A broken face is refused with its message; the open one stays.
    const std::string before = saved(s.state.document().face());
    CHECK_FALSE(s.frame->open(fs::path(CHARTOON_TEST_DATA_DIR) / "malformed/unknown-type.ctface"));
    CHECK_THAT(s.frame->lastError(), Catch::Contains("unknown component type 'chartoon.nope'"));
    CHECK(saved(s.state.document().face()) == before);
}

TEST_CASE("studio: a click selects the composite, a second the part inside, the editor's drawing matches its golden") {
    Studio s(fs::path(CHARTOON_SOURCE_DIR) / "repertoire/faces/round.ctface");
    wxUIActionSimulator sim;
    // On the right iris, away from its points (once the eye is selected they can be grabbed).
    click(sim, s.screen({262, 245}));
    CHECK(s.state.selection().ids() == std::vector<std::string>{"right.eye"});
    click(sim, s.screen({262, 245}));
    CHECK(s.state.selection().ids() == std::vector<std::string>{"right.iris"});
    click(sim, s.screen({200, 360})); // the mouth's lips
    CHECK(s.state.selection().ids() == std::vector<std::string>{"mouth"});
    settle();
    wxImage shot = s.frame->canvas()->snapshot(400, 500);
    auto golden = fs::path(CHARTOON_GOLDEN_DIR) / "studio-round-selected.png";
    auto actual = test::outputDir() / "studio-round-selected.png";
    shot.SaveFile(wxString(actual.string()), wxBITMAP_TYPE_PNG);
    if (std::getenv("CHARTOON_UPDATE_GOLDENS")) {
        shot.SaveFile(wxString(golden.string()), wxBITMAP_TYPE_PNG);
        return;
    }
    REQUIRE(fs::exists(golden));
    RasterCanvas a = RasterCanvas::readPng(actual), b = RasterCanvas::readPng(golden);
    auto d = test::compareImages(a, b, 3, test::outputDir() / "studio-round-selected-diff.png");
    INFO("actual " << actual << ", diff in " << test::outputDir());
    CHECK(d.differing <= 25);
}

TEST_CASE("studio: build a small animated face from nothing, try it, save it, render it with chartoon") {
    Studio s(blankFace());
    wxUIActionSimulator sim;
    FaceCanvas* canvas = s.frame->canvas();
    auto& doc = s.state.document();
    auto grid = [&] { return s.frame->properties()->grid(); };

    // A head: a polygon drawn by clicking, moved to a background layer and coloured.
    canvas->setTool(FaceCanvas::Tool::Polygon);
    for (Point p : {Point{120, 80}, Point{280, 80}, Point{330, 260}, Point{200, 440}, Point{70, 260}}) click(sim, s.screen(p));
    canvas->SetFocus();
    sim.Char(WXK_RETURN);
    settle(150);
    REQUIRE(doc.face().find("polygon"));
    grid()->ChangePropertyValue("layer", 0L); // bg0
    settle();
    wxVariant fill;
    fill << wxColour(240, 200, 160);
    grid()->ChangePropertyValue("p.fill", fill);
    settle();
    CHECK(doc.face().find("polygon")->layer.toString() == "bg0");
    CHECK(doc.face().find("polygon")->style.fill == Colour{240, 200, 160, 255});

    // An eye from the repertoire, with its own parameters.
    s.frame->palette()->askInsert = [](const std::string&) { return std::optional<PalettePanel::PartInsertChoice>({"left.", false}); };
    REQUIRE(s.frame->palette()->insert("part:" + (fs::path(CHARTOON_SOURCE_DIR) / "repertoire/features/eye.ctpart").string(), {150, 220}, s.frame));
    settle();
    CHECK(doc.face().find("left.eye"));
    CHECK(doc.face().profile.find("left.eye.open"));
    // Two dot eyes on one set of parameters: prefixed components, shared ids.
    const std::size_t before = doc.face().profile.size();
    for (const char* prefix : {"a.", "b."}) {
        s.frame->palette()->askInsert = [prefix](const std::string&) { return std::optional<PalettePanel::PartInsertChoice>({prefix, true}); };
        REQUIRE(s.frame->palette()->insert("part:" + (fs::path(CHARTOON_SOURCE_DIR) / "repertoire/features/eyes/dot.ctpart").string(), {100, 300}, s.frame));
        settle();
    }
    CHECK(doc.face().find("a.dot"));
    CHECK(doc.face().find("b.dot"));
    CHECK(doc.face().profile.size() == before + 4); // eye.open, eye.lower, gaze.x, gaze.y once
    CHECK(doc.face().profile.find("gaze.x"));

    // A brow as a point skeleton: its outer end stays (a fixed skeleton point: the joint),
    // its middle becomes a control point driven by a new parameter.
    REQUIRE(s.frame->palette()->insert("type:chartoon.point-skeleton", {220, 160}, s.frame));
    settle();
    const std::string brow = s.state.selection().ids().front();
    REQUIRE(s.frame->parameters()->addParameter("brow.y"));
    settle();
    s.state.selection().set({brow});
    s.state.changed(Change::Selection);
    settle();
    click(sim, s.screen(doc.face().find(brow)->points[1].rest));
    REQUIRE(s.state.selectedPoint());
    CHECK(s.state.selectedPoint()->index == 1);
    grid()->ChangePropertyValue("pt.kind", 0L);
    settle();
    const long browParam = static_cast<long>(*doc.face().profile.indexOf("brow.y")) + 1;
    grid()->ChangePropertyValue("pt.y.param", browParam);
    settle();
    REQUIRE(doc.face().find(brow)->points[1].y.parameter == "brow.y");
    // Up is smaller y: swap the range so that the parameter's max raises the brow.
    grid()->ChangePropertyValue("pt.y.max", wxVariant(doc.face().find(brow)->points[1].rest.y - 12));
    settle();
    grid()->ChangePropertyValue("pt.y.min", wxVariant(doc.face().find(brow)->points[1].rest.y + 5));
    settle();

    // Test Mode: drag the brow's middle up; the parameter goes to its max; the joint's side stays.
    s.state.testMode = true;
    s.state.changed(Change::Values);
    settle();
    const Point middle = doc.face().find(brow)->points[1].rest;
    const Point outerBody = s.state.pose().find(brow)->pointSets.at(0).points.at(0);
    dragTo(sim, s.screen(middle), s.screen({middle.x, middle.y - 40}));
    CHECK(s.state.values().get("brow.y") == Approx(1));
    const auto& body = s.state.pose().find(brow)->pointSets.at(0).points;
    CHECK(body.at(0) == outerBody);             // bound to the fixed point: stays
    CHECK(body.at(1).y == Approx(middle.y - 12 - 5)); // the body above the middle (5 above it) follows it up by 12
    wxImage shot = s.frame->canvas()->snapshot(400, 500);
    shot.SaveFile(wxString((test::outputDir() / "studio-from-nothing.png").string()), wxBITMAP_TYPE_PNG);
    s.state.testMode = false;

    // Saved, and rendered by the command with the brow raised.
    auto file = test::outputDir() / "gui-from-nothing.ctface";
    REQUIRE(s.frame->saveAs(file));
    auto png = test::outputDir() / "gui-from-nothing.png";
    auto r = test::runChartoon("render '" + file.string() + "' --set brow.y=1 --set left.eye.open=0 -o '" + png.string() + "'");
    INFO(r.err);
    CHECK(r.status == 0);
    CHECK(test::runChartoon("validate '" + file.string() + "'").status == 0);
}

TEST_CASE("studio: scale by a corner handle, copy by Ctrl+drag") {
    Studio s(fs::path(CHARTOON_SOURCE_DIR) / "repertoire/faces/default.ctface");
    wxUIActionSimulator sim;
    auto& doc = s.state.document();
    click(sim, s.screen({200, 300})); // the nose
    REQUIRE(s.state.selection().ids() == std::vector<std::string>{"nose"});
    Bounds before = selectionBounds(s.state);
    // The bottom-right corner dragged out by 20 units each way doubles neither side but grows both.
    dragTo(sim, s.screen({before.maxX, before.maxY}), s.screen({before.maxX + 20, before.maxY + 20}));
    Bounds after = selectionBounds(s.state);
    CHECK(after.minX == Approx(before.minX).margin(0.5));
    CHECK(after.maxX == Approx(before.maxX + 20).margin(1.5));
    CHECK(after.maxY == Approx(before.maxY + 20).margin(1.5));
    CHECK(doc.history().undoDescription() == "Scale nose");
    CHECK(doc.history().undoCount() == 1); // one drag, one step
    // Ctrl+drag leaves the nose and moves a copy.
    const Point nose0 = doc.face().find("nose")->points[0].rest;
    sim.KeyDown(WXK_CONTROL);
    dragTo(sim, s.screen({205, 300}), s.screen({265, 300}));
    sim.KeyUp(WXK_CONTROL);
    settle();
    REQUIRE(doc.face().find("nose-2"));
    CHECK(doc.face().find("nose")->points[0].rest == nose0);
    CHECK(doc.face().find("nose-2")->points[0].rest.x == Approx(nose0.x + 60).margin(2));
}

TEST_CASE("studio: face settings, an image from the palette, autosave") {
    Studio s(blankFace());
    auto& doc = s.state.document();
    wxPropertyGrid* grid = s.frame->properties()->grid();
    // Nothing selected: the grid shows the face.
    REQUIRE(grid->GetProperty("face.width"));
    grid->ChangePropertyValue("face.width", wxVariant(600.0));
    settle();
    CHECK(doc.face().width == 600);
    CHECK(doc.history().undoDescription() == "Change the face's settings");
    // An image, its file asked for.
    s.frame->palette()->askFile = [](const chartoon::ComponentType&) { return std::optional<std::string>((fs::path(CHARTOON_SOURCE_DIR) / "repertoire/images/flower.png").string()); };
    REQUIRE(s.frame->palette()->insert("type:chartoon.image", {300, 200}, s.frame));
    REQUIRE(doc.face().find("image"));
    CHECK(doc.face().find("image")->points.size() == 2);
    // The autosave holds the unsaved work, and loads.
    s.frame->autosaveNow();
    REQUIRE(fs::exists(s.frame->autosaveFile()));
    Face back = loadFace(s.frame->autosaveFile(), *registry);
    CHECK(back.width == 600);
    CHECK(back.find("image"));
    // Saving properly removes it, also when saved under another name.
    const fs::path autosaved = s.frame->autosaveFile();
    REQUIRE(s.frame->saveAs(test::outputDir() / "gui-settings.ctface"));
    CHECK_FALSE(fs::exists(autosaved));
    CHECK_FALSE(fs::exists(s.frame->autosaveFile()));
}

TEST_CASE("studio: after a crash the recovered edits stay unsaved until saved or discarded") {
    // The file, and a newer autosave holding an edit the killed session never saved.
    const fs::path file = test::outputDir() / "gui-crashed.ctface";
    fs::copy_file(blankFace(), file, fs::copy_options::overwrite_existing);
    std::vector<std::string> asked;
    auto answers = std::make_shared<std::vector<int>>();
    auto ask = [&asked, answers](const std::string& message, const std::string&, long) {
        asked.push_back(message);
        if (answers->empty()) return wxCANCEL;
        int a = answers->front();
        answers->erase(answers->begin());
        return a;
    };
    fs::path autosave;
    {
        Studio probe(file);
        autosave = probe.frame->autosaveFile();
    }
    Face edited = loadFace(file, *registry);
    edited.width = 640;
    fs::create_directories(autosave.parent_path());
    saveFace(edited, autosave);
    fs::last_write_time(autosave, fs::last_write_time(file) + std::chrono::seconds(5));

    *answers = {wxYES};
    {
        Studio s(file, ask);
        REQUIRE(asked.size() == 1);
        CHECK_THAT(asked[0], Catch::Contains("Recover it?"));
        CHECK(s.state.document().face().width == 640);
        // Modified, though nothing was done since: closing must ask.
        CHECK(s.state.document().modified());
        CHECK(fs::exists(autosave));
        // Cancel keeps everything.
        *answers = {wxCANCEL};
        CHECK_FALSE(s.frame->confirmDiscard());
        CHECK(fs::exists(autosave));
        CHECK(s.state.document().modified());
        // No discards the recovered edits and their autosave on purpose.
        *answers = {wxNO};
        CHECK(s.frame->confirmDiscard());
        CHECK_FALSE(fs::exists(autosave));
    }
    // Recovered again and saved: the file has the edit, the autosave is gone.
    saveFace(edited, autosave);
    fs::last_write_time(autosave, fs::last_write_time(file) + std::chrono::seconds(5));
    *answers = {wxYES};
    {
        Studio s(file, ask);
        REQUIRE(s.state.document().modified());
        REQUIRE(s.frame->save());
        CHECK_FALSE(s.state.document().modified());
        CHECK_FALSE(fs::exists(autosave));
    }
    CHECK(loadFace(file, *registry).width == 640);
}

TEST_CASE("studio: P and L typed on the canvas start drawing a polygon and a polyline") {
    Studio s(blankFace());
    wxUIActionSimulator sim;
    FaceCanvas* canvas = s.frame->canvas();
    click(sim, s.screen({20, 480})); // the canvas takes the focus
    REQUIRE(canvas->tool() == FaceCanvas::Tool::Select);
    sim.Char('p');
    settle();
    CHECK(canvas->tool() == FaceCanvas::Tool::Polygon);
    // Three clicks and Enter make a polygon.
    click(sim, s.screen({100, 100}));
    click(sim, s.screen({200, 100}));
    click(sim, s.screen({150, 200}));
    sim.Char(WXK_RETURN);
    settle();
    CHECK(s.state.document().face().components().size() == 1);
    CHECK(s.state.document().face().components()[0]->typeId() == "chartoon.polygon");
    CHECK(canvas->tool() == FaceCanvas::Tool::Select);
    sim.Char('l');
    settle();
    CHECK(canvas->tool() == FaceCanvas::Tool::Polyline);
    sim.Char(WXK_ESCAPE);
    settle();
    CHECK(canvas->tool() == FaceCanvas::Tool::Select);
}

namespace {

// Runs the context-menu entry with this label; false when the menu does not offer it.
bool runMenu(FaceCanvas* canvas, const std::string& label) {
    for (auto& item : canvas->menuItems())
        if (item.label == label) {
            item.run();
            settle();
            return true;
        }
    return false;
}

bool offers(FaceCanvas* canvas, const std::string& label) {
    for (const auto& item : canvas->menuItems())
        if (item.label == label) return true;
    return false;
}

} // namespace

TEST_CASE("studio: the palette shows every type, the refused ones with their reason") {
    Registry withTests;
    loadPlugins(withTests, defaultPluginDirectories());
    loadPlugins(withTests, {CHARTOON_BAD_PLUGIN_DIR});
    Studio s(blankFace(), {}, &withTests);
    PalettePanel* palette = s.frame->palette();
    std::string error;
    s.state.onError = [&](const std::string& m) { error = m; };
    auto reasonFor = [&](const std::string& type) -> std::optional<std::string> {
        // Types come first, in id order, as the registry lists them.
        const auto types = withTests.componentTypes();
        for (std::size_t i = 0; i < types.size(); ++i)
            if (types[i]->id == type) return palette->refusal(i);
        return std::nullopt;
    };
    CHECK(reasonFor("chartoon.polygon") == std::string());
    CHECK(reasonFor("chartoon.point-skeleton") == std::string());
    CHECK_THAT(reasonFor("chartoon.composite").value_or("?"), Catch::Contains("made by grouping components"));
    // The star of a plugin author: its factory makes no points, and it is listed, not dropped.
    CHECK_THAT(reasonFor("test.star").value_or("?"), Catch::Contains("offers no shape to start from"));
    CHECK(palette->rows() >= withTests.componentTypes().size());
    // Placing a refused one says why and adds nothing.
    CHECK_FALSE(palette->insert("type:chartoon.composite", {200, 200}, s.frame));
    CHECK_THAT(error, Catch::Contains("Composite cannot be placed from the palette: a composite is made by grouping"));
    CHECK(s.state.document().face().components().empty());
    // A placeable one is the type's own default, checked.
    REQUIRE(palette->insert("type:chartoon.edge-skeleton", {200, 200}, s.frame));
    CHECK(s.state.document().face().components().size() == 1);
    CHECK(s.state.document().history().undoCount() == 1);
}

TEST_CASE("studio: segments only where a type has them, masters with their parameter, Test Mode in and out, renaming") {
    Studio s(fs::path(CHARTOON_SOURCE_DIR) / "repertoire/faces/default.ctface");
    FaceCanvas* canvas = s.frame->canvas();
    auto& doc = s.state.document();
    auto pick = [&](const std::string& component, std::size_t point) {
        s.state.selection().set({component});
        s.state.selectedPoint() = PointRef{component, point};
        s.state.changed(Change::Selection);
        settle();
    };
    // An ellipse's points have no segments: no segment entries. A polygon's have.
    pick("head", 1);
    CHECK_FALSE(offers(canvas, "Smooth the segment after it"));
    CHECK_FALSE(offers(canvas, "Hide the segment after it"));
    // An ellipse has exactly three points: neither added nor deleted from the menu.
    CHECK_FALSE(offers(canvas, "Delete point"));
    CHECK_FALSE(offers(canvas, "Add a point after this one"));
    CHECK(offers(canvas, "Make fixed"));
    CHECK_FALSE(offers(canvas, "Make frozen")); // it is frozen already
    pick("nose", 0); // nose segments: smooth 1-2, invisible 3
    CHECK(offers(canvas, "Delete point"));              // 4 points: a polygon keeps 3
    CHECK(offers(canvas, "Add a point after this one"));
    REQUIRE(runMenu(canvas, "Smooth the segment after it"));
    CHECK(*doc.face().find("nose")->property("smooth") == "0-2");
    CHECK(offers(canvas, "Straighten the segment after it"));
    pick("nose", 3);
    CHECK(offers(canvas, "Show the segment after it")); // 3 is invisible already

    // Make a master from the menu: it asks for the parameter; one step makes the parameter,
    // the master and a range whose crosses stand apart.
    std::string askedFor;
    s.state.askMaster = [&](const std::string& component, std::size_t index, char axis) -> std::optional<core::MasterSetup> {
        askedFor = component + "/" + std::to_string(index) + axis;
        return masterSetupFor(doc.face(), component, doc.face().find(component)->points[index], "nose.tip", axis);
    };
    pick("nose", 0);
    const std::size_t steps = doc.history().undoCount();
    REQUIRE(runMenu(canvas, "Make master (control point)…"));
    CHECK(askedFor == "nose/0y");
    CHECK(doc.history().undoCount() == steps + 1);
    const ControlPoint& tip = doc.face().find("nose")->points[0];
    CHECK(tip.kind == PointKind::Master);
    CHECK(tip.y.parameter == "nose.tip");
    // At the parameter's max the point rises (y up the screen is less): a smile's corners do.
    CHECK(tip.y.atMin == Approx(tip.rest.y + 10));
    CHECK(tip.y.atMax == Approx(tip.rest.y - 10));
    REQUIRE(doc.face().profile.find("nose.tip"));
    REQUIRE(doc.undo());
    s.state.changed(Change::Document);
    CHECK_FALSE(doc.face().profile.find("nose.tip"));

    // A master without a parameter shows faint crosses; dragging one out asks, then the
    // range ends where it was let go (and mirrored on the other side).
    core::setPointKind(doc, "nose", 2, PointKind::Master);
    pick("nose", 2);
    const Point rest = doc.face().find("nose")->points[2].rest;
    wxUIActionSimulator sim;
    askedFor.clear();
    dragTo(sim, s.screen({rest.x, rest.y - 10}), s.screen({rest.x, rest.y - 30}));
    CHECK(askedFor == "nose/2y");
    const ControlPoint& dragged = doc.face().find("nose")->points[2];
    CHECK(dragged.y.parameter == "nose.tip");
    // The upper cross is the max: dragged 30 up, the max is there and the min mirrors it.
    CHECK(dragged.y.atMax == Approx(rest.y - 30).margin(1.5));
    CHECK(dragged.y.atMin == Approx(rest.y + 30).margin(1.5));

    // A slider moved outside Test Mode enters it, and the panel says so; leaving puts the
    // sliders and the canvas back at neutral together.
    REQUIRE_FALSE(s.state.testMode);
    CHECK_THAT(s.frame->paneCaption("parameters").utf8_string(), Catch::Contains("at neutral"));
    wxSlider* slider = s.frame->parameters()->slider("mouth.open");
    REQUIRE(slider);
    slider->SetValue(800);
    wxCommandEvent moved(wxEVT_SLIDER, slider->GetId());
    moved.SetEventObject(slider);
    slider->GetEventHandler()->ProcessEvent(moved);
    settle();
    CHECK(s.state.testMode);
    CHECK_THAT(s.frame->paneCaption("parameters").utf8_string(), Catch::Contains("Test Mode"));
    CHECK(s.frame->GetStatusBar()->GetStatusText(2) == "Test Mode");
    // In Test Mode a grabbed point names its component in the status bar.
    s.state.selection().clear();
    s.state.selectedPoint() = PointRef{"mouth", 1};
    s.state.changed(Change::Selection);
    settle();
    CHECK_THAT(s.frame->GetStatusBar()->GetStatusText(1).utf8_string(), Catch::StartsWith("mouth  · point 1"));
    s.state.setTestMode(false);
    settle();
    CHECK(s.state.testValues.empty());
    const Parameter* open = doc.face().profile.find("mouth.open");
    CHECK(slider->GetValue() == static_cast<int>(std::lround((open->neutral - open->min) / (open->max - open->min) * 1000)));

    // Rename a component from its properties: the selection follows, undo puts it back.
    s.state.selection().set({"flower"});
    s.state.selectedPoint().reset();
    s.state.changed(Change::Selection);
    settle();
    s.frame->properties()->grid()->ChangePropertyValue("c.id", wxString("daisy"));
    settle();
    CHECK(doc.face().find("daisy"));
    CHECK(s.state.selection().ids() == std::vector<std::string>{"daisy"});
    CHECK(doc.history().undoDescription() == "Rename flower to daisy");
}

TEST_CASE("studio: a component hidden for good is drawn faintly in the editor, not at all in Test Mode") {
    Studio s(fs::path(CHARTOON_SOURCE_DIR) / "repertoire/faces/default.ctface");
    auto& doc = s.state.document();
    // The flower image, in the top right: its middle pixel before and after.
    const Component& flower = *doc.face().find("flower");
    const Point mid = lerp(flower.points[0].rest, flower.points[1].rest, 0.5);
    auto pixel = [&](wxImage& img) {
        const double k = 400.0 / doc.face().width;
        const int x = static_cast<int>(mid.x * k), y = static_cast<int>(mid.y * k);
        return std::array<int, 3>{img.GetRed(x, y), img.GetGreen(x, y), img.GetBlue(x, y)};
    };
    wxImage shown = s.frame->canvas()->snapshot(400, 500);
    core::setProperty(doc, "flower", "hidden", "true");
    s.state.changed(Change::Document);
    settle();
    wxImage ghost = s.frame->canvas()->snapshot(400, 500);
    ghost.SaveFile((test::outputDir() / "gui-hidden-ghosted.png").string(), wxBITMAP_TYPE_PNG);
    s.state.setTestMode(true);
    settle();
    wxImage gone = s.frame->canvas()->snapshot(400, 500);
    const auto a = pixel(shown), g = pixel(ghost), n = pixel(gone);
    // Ghosted: a quarter of the way from the background to the picture, channel by channel.
    for (int c = 0; c < 3; ++c) {
        INFO("channel " << c << ": shown " << a[c] << ", ghosted " << g[c] << ", gone " << n[c]);
        CHECK(std::abs(g[c] - (n[c] + (a[c] - n[c]) / 4.0)) <= 3);
    }
    CHECK(a != n); // the picture differs from what is behind it there
}

TEST_CASE("studio: Make master asks which way its max goes and how far, showing it on the canvas as it is chosen") {
    Studio s(fs::path(CHARTOON_SOURCE_DIR) / "repertoire/faces/default.ctface");
    auto& doc = s.state.document();
    FaceCanvas* canvas = s.frame->canvas();
    // The nose's first point, frozen: a master of a new parameter, through the dialog itself.
    REQUIRE(canvas->grabPointForMenu(canvas->toWindow(doc.face().find("nose")->points[0].rest)));
    const std::size_t point = s.state.selectedPoint()->index;
    const double rest = doc.face().find("nose")->points[point].rest.y;
    const std::size_t steps = doc.history().undoCount();
    std::vector<std::pair<double, double>> seen; // the tried range, (at min, at max), each time
    auto tried = [&] {
        const ControlPoint& q = doc.face().find("nose")->points[point];
        seen.push_back({q.y.atMin, q.y.atMax});
    };
    bool answered = false;
    auto findIn = [](wxWindow* top, const char* name) { return wxWindow::FindWindowByName(name, top); };
    s.frame->CallAfter([&] {
        wxWindow* dialog = nullptr;
        for (wxWindow* w : wxTopLevelWindows)
            if (dynamic_cast<wxDialog*>(w) && w->IsShown()) dialog = w;
        REQUIRE(dialog);
        tried(); // as it opened: the suggestion, shown already
        auto* way = dynamic_cast<wxRadioBox*>(findIn(dialog, "master-direction"));
        auto* reach = dynamic_cast<wxSpinCtrlDouble*>(findIn(dialog, "master-reach"));
        REQUIRE(way);
        REQUIRE(reach);
        way->SetSelection(1); // down at its max
        wxCommandEvent e(wxEVT_RADIOBOX, way->GetId());
        e.SetEventObject(way);
        way->GetEventHandler()->ProcessEvent(e);
        tried();
        reach->SetValue(25);
        wxSpinDoubleEvent r(wxEVT_SPINCTRLDOUBLE, reach->GetId(), 25);
        r.SetEventObject(reach);
        reach->GetEventHandler()->ProcessEvent(r);
        tried();
        answered = true;
        dynamic_cast<wxDialog*>(dialog)->EndModal(wxID_OK);
    });
    REQUIRE(runMenu(canvas, "Make master (control point)…"));
    REQUIRE(answered);
    REQUIRE(seen.size() == 3);
    // Suggested: up at its max, 10 either side; then down; then 25 away.
    CHECK(seen[0] == std::pair{rest + 10, rest - 10});
    CHECK(seen[1] == std::pair{rest - 10, rest + 10});
    CHECK(seen[2] == std::pair{rest - 25, rest + 25});
    // Chosen: one step, as the last preview showed it.
    CHECK(doc.history().undoCount() == steps + 1);
    const ControlPoint& q = doc.face().find("nose")->points[point];
    CHECK(q.kind == PointKind::Master);
    CHECK(q.y.atMin == rest - 25);
    CHECK(q.y.atMax == rest + 25);
    // The new parameter's group is its kin's ("nose.…" has none: the component's).
    REQUIRE(doc.face().profile.find(q.y.parameter));

    // Cancelled: nothing is left of what was tried.
    REQUIRE(doc.undo());
    s.state.changed(Change::Document);
    REQUIRE(canvas->grabPointForMenu(canvas->toWindow(doc.face().find("nose")->points[0].rest)));
    const std::string before = writeXmlText(faceToXml(doc.face(), "."));
    s.frame->CallAfter([&] {
        for (wxWindow* w : wxTopLevelWindows)
            if (auto* d = dynamic_cast<wxDialog*>(w); d && d->IsShown()) d->EndModal(wxID_CANCEL);
    });
    REQUIRE(runMenu(canvas, "Make master (control point)…"));
    CHECK(writeXmlText(faceToXml(doc.face(), ".")) == before);
    CHECK(doc.history().undoCount() == steps);
    // Nor can Redo bring back what was only tried.
    CHECK_FALSE(doc.history().canRedo());
}

TEST_CASE("studio: a parameter's group is shown once, whichever component made it") {
    Studio s(fs::path(CHARTOON_SOURCE_DIR) / "repertoire/faces/default.ctface");
    // A mouth parameter added last (after the cheeks' group): it joins the mouth's heading.
    REQUIRE(s.state.run([&] { core::addParameter(s.state.document(), {"mouth.pout", "Pout", "mouth", 0, 0, 1, 0}); }));
    settle(150);
    int headings = 0;
    for (wxWindow* w : s.frame->parameters()->GetChildren())
        if (w->GetName() == "group:mouth") ++headings;
    CHECK(headings == 1);
    // A new parameter named like the mouth's gets the mouth's group.
    const ControlPoint& p = s.state.document().face().find("nose")->points[0];
    CHECK(masterSetupFor(s.state.document().face(), "nose", p, "mouth.sneer", 'y').create->group == "mouth");
    CHECK(masterSetupFor(s.state.document().face(), "nose", p, "snout", 'y').create->group == "nose");
}

TEST_CASE("studio: a right-click on a point of a component not selected offers the point's operations, in Test Mode too") {
    Studio s(fs::path(CHARTOON_SOURCE_DIR) / "repertoire/faces/default.ctface");
    FaceCanvas* canvas = s.frame->canvas();
    auto labels = [&] {
        std::vector<std::string> out;
        for (const auto& item : canvas->menuItems()) out.push_back(item.label);
        return out;
    };
    auto has = [](const std::vector<std::string>& l, const std::string& x) { return std::find(l.begin(), l.end(), x) != l.end(); };
    // The mouth's left corner (150, 368), nothing selected.
    REQUIRE(s.state.selection().empty());
    REQUIRE(canvas->grabPointForMenu(canvas->toWindow({150, 368})));
    CHECK(s.state.selection().ids() == std::vector<std::string>{"mouth"});
    REQUIRE(s.state.selectedPoint());
    CHECK(s.state.selectedPoint()->index == 0);
    CHECK(has(labels(), "Make frozen"));
    CHECK(has(labels(), "Add a point after this one"));
    // In Test Mode, the same.
    s.state.selection().clear();
    s.state.selectedPoint().reset();
    s.state.setTestMode(true);
    settle(50);
    REQUIRE(canvas->grabPointForMenu(canvas->toWindow({150, 368})));
    CHECK(has(labels(), "Make frozen"));
    // Away from every point, nothing is grabbed (the click selects as a click does).
    CHECK_FALSE(canvas->grabPointForMenu(canvas->toWindow({5, 5})));
    // A locked layer's points are not offered.
    s.state.setTestMode(false);
    s.state.lockedLayers[s.state.document().face().find("mouth")->layer.order()] = true;
    CHECK_FALSE(canvas->grabPointForMenu(canvas->toWindow({150, 368})));
}

TEST_CASE("studio: Fit shows every component, one dragged off the canvas among them") {
    Studio s(fs::path(CHARTOON_SOURCE_DIR) / "repertoire/faces/default.ctface");
    FaceCanvas* canvas = s.frame->canvas();
    const wxSize size = canvas->GetClientSize();
    auto onScreen = [&](const std::string& id) {
        const PosedComponent* pc = s.state.pose().find(id);
        REQUIRE(pc);
        const Bounds b = pc->bounds();
        const wxPoint a = canvas->toWindow({b.minX, b.minY}), z = canvas->toWindow({b.maxX, b.maxY});
        return a.x >= 0 && a.y >= 0 && z.x <= size.x && z.y <= size.y;
    };
    // The brow dragged 700 units right, far past the canvas (400 wide) and the window.
    REQUIRE(s.state.run([&] { core::moveComponents(s.state.document(), {"brow.left"}, {700, 300}, ""); }));
    settle(100);
    CHECK_FALSE(onScreen("brow.left"));
    canvas->fit();
    settle(100);
    CHECK(onScreen("brow.left"));
    CHECK(onScreen("head"));
    // With everything back on the canvas, Fit is the canvas as it fits the window.
    REQUIRE(s.state.document().undo());
    s.state.changed(Change::Document);
    canvas->fit();
    settle(100);
    const wxPoint corner = canvas->toWindow({0, 0}), far = canvas->toWindow({400, 500});
    CHECK((corner.x <= 12 || corner.y <= 12)); // the canvas touches the window's margin
    CHECK(far.x <= size.x);
    CHECK(far.y <= size.y);
}

TEST_CASE("studio: Properties show the value kept, and say beside it why one typed was refused") {
    Studio s(fs::path(CHARTOON_SOURCE_DIR) / "repertoire/faces/default.ctface");
    PropertiesPanel* panel = s.frame->properties();
    wxPropertyGrid* grid = panel->grid();
    auto shown = [&](const char* key) { return grid->GetPropertyByName(key)->GetValue().GetDouble(); };
    // The face: a canvas 100 wide to the left is refused, the width stays 400 and shows 400.
    grid->ChangePropertyValue("face.width", -100.0);
    settle(200);
    CHECK_THAT(panel->reason(), Catch::Contains("Canvas width") && Catch::Contains("positive width"));
    CHECK(s.state.document().face().width == 400);
    CHECK(shown("face.width") == 400);
    CHECK_FALSE(s.frame->infoBar()->IsShown()); // said beside the field, not over the canvas
    // A component: opacity 5 and a line width of −5, each with its range.
    s.state.selection().set({"nose"});
    s.state.changed(Change::Selection);
    settle(150);
    const double width = s.state.document().face().find("nose")->style.strokeWidth;
    grid->ChangePropertyValue("p.opacity", 5.0);
    settle(200);
    CHECK_THAT(panel->reason(), Catch::Contains("Opacity: 5 was not kept: it is from 0 to 1 (it stays 1)"));
    CHECK(shown("p.opacity") == 1);
    grid->ChangePropertyValue("p.stroke-width", -5.0);
    settle(200);
    CHECK_THAT(panel->reason(), Catch::Contains("Line width: -5 was not kept: it is from 0 to 100"));
    CHECK(shown("p.stroke-width") == width);
    CHECK(s.state.document().face().find("nose")->style.strokeWidth == width);
    // A value that is kept clears the reason.
    grid->ChangePropertyValue("p.opacity", 0.5);
    settle(200);
    CHECK(panel->reason().empty());
    CHECK(s.state.document().face().find("nose")->style.opacity == 0.5);
    // A word typed in a number's field: told beside it, no box to click away.
    grid->SelectProperty("p.opacity", true);
    settle(100);
    wxUIActionSimulator sim;
    sim.Text("abc");
    sim.Char(WXK_RETURN);
    settle(300);
    CHECK_THAT(panel->reason(), Catch::Contains("Opacity: that is not a number (Esc puts back"));
    CHECK(s.state.document().face().find("nose")->style.opacity == 0.5);
    sim.Char(WXK_ESCAPE);
    settle(100);
    // Another component shown: the reason was about the nose's field, and goes.
    grid->ChangePropertyValue("p.opacity", 5.0);
    settle(200);
    REQUIRE_FALSE(panel->reason().empty());
    s.state.selection().set({"head"});
    s.state.changed(Change::Selection);
    settle(150);
    CHECK(panel->reason().empty());
}

TEST_CASE("studio: a closed panel comes back from View, Panels; Reset layout; an info bar lies over the canvas, whole") {
    Studio s(fs::path(CHARTOON_SOURCE_DIR) / "repertoire/faces/default.ctface");
    wxMenuBar* bar = s.frame->GetMenuBar();
    // The menu's entry, as a person finds it: View ▸ Panels ▸ Layers.
    const int layersItem = bar->FindMenuItem("View", "Layers");
    REQUIRE(layersItem != wxNOT_FOUND);
    auto choose = [&](int id) {
        wxCommandEvent e(wxEVT_MENU, id);
        s.frame->GetEventHandler()->ProcessEvent(e);
        settle(150);
    };
    // Closed by its close button (the pane hides), then brought back from the menu.
    s.frame->showPane("layers", false);
    settle(100);
    REQUIRE_FALSE(s.frame->paneShown("layers"));
    choose(layersItem);
    CHECK(s.frame->paneShown("layers"));
    CHECK(s.frame->layers()->IsShownOnScreen());
    // Reset layout: every pane where it was at first (the score hidden until it is wanted).
    s.frame->showPane("palette", false);
    s.frame->showPane("properties", false);
    s.frame->showScore();
    settle(100);
    const int resetItem = bar->FindMenuItem("View", "Reset layout");
    REQUIRE(resetItem != wxNOT_FOUND);
    choose(resetItem);
    for (const char* p : {"palette", "layers", "parameters", "properties"}) {
        INFO(p);
        CHECK(s.frame->paneShown(p));
    }
    CHECK_FALSE(s.frame->paneShown("score"));
    // With an animation open, the score stays; in Test Mode, the Parameters panel says so.
    s.frame->score()->newAnimation();
    s.frame->showScore();
    s.state.setTestMode(true);
    settle(100);
    choose(resetItem);
    CHECK(s.frame->paneShown("score"));
    CHECK_THAT(s.frame->paneCaption("parameters").utf8_string(), Catch::Contains("Test Mode"));
    s.state.setTestMode(false);

    // A problem's info bar does not push the drawing down under the pointer, and a long one
    // is shown whole.
    const wxPoint before = s.frame->canvas()->GetScreenPosition();
    std::string longMessage = "/a/long/path/to/a/map/that/does/not/fit.ctmap: none of the map's 3 entries fits this source and face";
    for (int i = 0; i < 4; ++i) longMessage += " (mouth.open: not a parameter of the face; mouth.wide: not a parameter of the face)";
    s.frame->showError(longMessage);
    settle(300);
    CHECK(s.frame->canvas()->GetScreenPosition() == before);
    wxInfoBar* info = s.frame->infoBar();
    REQUIRE(info->IsShown());
    CHECK(info->GetScreenPosition().y <= before.y + 1); // over the canvas's top
    CHECK(info->GetSize().y >= info->GetBestHeight(info->GetSize().x));
    CHECK(info->GetSize().x >= s.frame->canvas()->GetSize().x - 1);
}

TEST_CASE("studio: a layout saved on a bigger screen is made to fit this one") {
    // Left by a session on a 4K screen: the score 1600 pixels tall, the right panels 1200 wide.
    wxConfig::Get()->Write("/layout/perspective", "layout2|name=canvas;caption=;state=768;dir=5;layer=0;row=0;pos=0;prop=100000;bestw=-1;besth=-1;minw=-1;minh=-1;maxw=-1;maxh=-1;floatx=-1;floaty=-1;floatw=-1;floath=-1|"
        "name=score;caption=Animation Editor: the score;state=2044;dir=3;layer=0;row=0;pos=0;prop=100000;bestw=900;besth=320;minw=300;minh=220;maxw=-1;maxh=-1;floatx=-1;floaty=-1;floatw=-1;floath=-1|"
        "name=parameters;caption=Parameters;state=2044;dir=2;layer=0;row=0;pos=0;prop=100000;bestw=340;besth=400;minw=-1;minh=-1;maxw=-1;maxh=-1;floatx=-1;floaty=-1;floatw=-1;floath=-1|"
        "name=properties;caption=Properties;state=2044;dir=2;layer=0;row=0;pos=1;prop=100000;bestw=340;besth=300;minw=-1;minh=-1;maxw=-1;maxh=-1;floatx=-1;floaty=-1;floatw=-1;floath=-1|"
        "name=palette;caption=Components;state=2044;dir=4;layer=0;row=0;pos=0;prop=100000;bestw=300;besth=400;minw=240;minh=200;maxw=-1;maxh=-1;floatx=5000;floaty=3000;floatw=300;floath=400|"
        "name=layers;caption=Layers;state=2044;dir=4;layer=0;row=0;pos=1;prop=100000;bestw=300;besth=300;minw=-1;minh=-1;maxw=-1;maxh=-1;floatx=-1;floaty=-1;floatw=-1;floath=-1|"
        "dock_size(5,0,0)=10|dock_size(3,0,0)=1600|dock_size(2,0,0)=1200|dock_size(4,0,0)=302|");
    wxConfig::Get()->Flush();
    {
        Studio s(fs::path(CHARTOON_SOURCE_DIR) / "repertoire/faces/default.ctface");
        s.frame->showScore();
        settle(300);
        // The screen here is 1400×900: the score at most a third of its height, the right
        // panels a quarter of its width, and the canvas keeps room to draw.
        CHECK(s.frame->score()->GetSize().y <= 900 / 3 + 40);
        CHECK(s.frame->parameters()->GetSize().x <= 1400 / 4 + 10);
        CHECK(s.frame->canvas()->GetSize().x >= 400);
        CHECK(s.frame->canvas()->GetSize().y >= 200);
    }
    wxConfig::Get()->DeleteEntry("/layout/perspective");
}

TEST_CASE("studio: panels update from what changed: a drag rebuilds none of them") {
    Studio s(fs::path(CHARTOON_SOURCE_DIR) / "repertoire/faces/default.ctface");
    auto& doc = s.state.document();
    s.state.selection().set({"nose"});
    s.state.changed(Change::Selection);
    settle();
    auto counts = [&] { return std::array<int, 3>{s.frame->layers()->rebuilds(), s.frame->properties()->rebuilds(), s.frame->parameters()->rebuilds()}; };
    const auto before = counts();
    // A drag: ten moves of the nose, merged into one step; nothing any panel shows changes.
    for (int i = 1; i <= 10; ++i) s.state.run([&] { core::moveComponents(doc, {"nose"}, {1, 0}, "drag"); });
    settle();
    CHECK(counts() == before);
    CHECK(doc.history().undoDescription() == "Move nose");
    // Its fill: the properties show it; the layers and the sliders do not.
    s.state.run([&] { core::setProperty(doc, "nose", "fill", "#ff0000"); });
    settle();
    CHECK(counts() == std::array<int, 3>{before[0], before[1] + 1, before[2]});
    // A new parameter: the sliders (and the parameter choices of the properties).
    s.state.run([&] { core::addParameter(doc, {"nose.wiggle", "Wiggle", "nose", -1, 0, 1, 0}); });
    settle();
    CHECK(counts() == std::array<int, 3>{before[0], before[1] + 2, before[2] + 1});
    // A new layer for it: the layers list.
    s.state.run([&] { core::setLayer(doc, {"nose"}, Layer{Layer::Kind::Foreground, 7}); });
    settle();
    CHECK(counts()[0] == before[0] + 1);
    // Undo tells the panels too: the layer goes back.
    REQUIRE(doc.undo());
    s.state.changed(Change::Document);
    settle();
    CHECK(counts()[0] == before[0] + 2);
}

TEST_CASE("studio: a face whose image is missing opens, says so, and is mended by pointing at the file") {
    Studio s(fs::path(CHARTOON_SOURCE_DIR) / "tests/data/missing-image.ctface");
    REQUIRE(s.state.hasDocument());
    CHECK(s.state.document().face().find("pic"));
    CHECK_THAT(s.frame->lastError(), Catch::Contains("Opened, with warnings"));
    CHECK_THAT(s.frame->lastError(), Catch::Contains("image 'no-such-picture.png' is missing"));
    const std::string flower = (fs::path(CHARTOON_SOURCE_DIR) / "repertoire/images/flower.png").string();
    REQUIRE(s.state.run([&] { core::setProperty(s.state.document(), "pic", "src", flower); }));
    ParameterValues v(s.state.document().face().profile);
    CHECK(pose(s.state.document().face(), v).find("pic")->drawables.at(0).kind == Drawable::Kind::Image);
}

TEST_CASE("studio: two faces of one name in two folders keep two autosaves") {
    const fs::path a = test::outputDir() / "gui-autosave-a" / "face.ctface", b = test::outputDir() / "gui-autosave-b" / "face.ctface";
    for (const auto& f : {a, b}) {
        fs::create_directories(f.parent_path());
        fs::copy_file(blankFace(), f, fs::copy_options::overwrite_existing);
    }
    fs::path first, second;
    {
        Studio s(a);
        first = s.frame->autosaveFile();
    }
    {
        Studio s(b);
        second = s.frame->autosaveFile();
    }
    CHECK(first != second);
    CHECK(first.parent_path() == second.parent_path());
    CHECK_THAT(first.filename().string(), Catch::StartsWith("face-"));
}

