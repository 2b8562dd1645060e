// The Animation Editor's score in the studio, on the virtual display, driven by simulated mouse
// and keys: knots added and dragged and read back from the saved file, a slice across two
// staves run through an operator's generated dialog, a slice copied in one tab and pasted
// mirrored into another, and the cursor posing the face in the Face Editor's canvas.
#include "face_canvas.hpp"
#include "score_panel.hpp"
#include "studio_gui_support.hpp"

#include <chartoon/animation_file.hpp>
#include <chartoon/core/commands.hpp>
#include <chartoon/movie_script.hpp>

#include <catch2/catch.hpp>

#include <wx/dialog.h>
#include <wx/textctrl.h>

#include <algorithm>
#include <chrono>
#include <cmath>

using namespace chartoon;
using namespace chartoon::studio;
using namespace chartoon::studio::gui;

namespace {

const fs::path repertoire = fs::path(CHARTOON_SOURCE_DIR) / "repertoire";

// Where (t, v) of a parameter's staff is on the screen.
wxPoint onStaff(ScoreCanvas* c, const std::string& parameter, double t, double v) {
    const score::ScoreLayout L = c->layout();
    const score::Staff* s = L.staffOf(parameter);
    REQUIRE(s != nullptr);
    return c->ClientToScreen(wxPoint(static_cast<int>(std::lround(L.xAt(t))), static_cast<int>(std::lround(L.yAt(*s, v)))));
}

// Scrolls the score so that the parameter's staff is the first under the ruler.
void reveal(ScoreCanvas* c, const std::string& parameter) {
    const score::ScoreLayout L = c->layout();
    const score::Staff* s = L.staffOf(parameter);
    REQUIRE(s != nullptr);
    c->view().scrollY += s->area.y - L.staves().y;
    c->Refresh();
    settle(60);
}

wxPoint onRuler(ScoreCanvas* c, double t) {
    const score::ScoreLayout L = c->layout();
    return c->ClientToScreen(wxPoint(static_cast<int>(std::lround(L.xAt(t))), L.ruler().y + 22));
}

// A score showing 0–3.7 s at 300 pixels a second (a frame is 12 pixels: a pointer a pixel or two
// off still lands on the frame meant) with short staves, so that every group fits.
ScoreCanvas* showScore(Studio& s, ScoreCanvas* c) {
    REQUIRE(c != nullptr);
    s.frame->showScore();
    settle(300);
    c->view().timeStart = 0;
    c->view().pixelsPerSecond = 300;
    c->view().valueZoom = 0.62;
    c->Refresh();
    settle(100);
    return c;
}

const std::vector<Knot>& knots(ScoreCanvas* c, const std::string& p) {
    const Channel* ch = c->document().animation().find(p);
    REQUIRE(ch != nullptr);
    return ch->knots;
}

} // namespace

TEST_CASE("score: a release where the last move did not reach ends the drag there") {
    Studio s(repertoire / "faces/default.ctface");
    ScoreCanvas* c = showScore(s, s.frame->score()->newAnimation());
    wxUIActionSimulator sim;
    click(sim, onStaff(c, "brow.left.y", 1.0, 0.5));
    REQUIRE(knots(c, "brow.left.y").size() == 1);
    const Knot first = knots(c, "brow.left.y")[0];
    // The mouse's events handed to the canvas itself: a press on the knot, one move half way,
    // and the release at 1.6 s with no move there before it (as when a busy machine drops it).
    auto send = [&](wxEventType type, wxPoint screen, bool down) {
        wxMouseEvent e(type);
        const wxPoint at = c->ScreenToClient(screen);
        e.m_x = at.x;
        e.m_y = at.y;
        e.m_leftDown = down;
        e.SetEventObject(c);
        c->GetEventHandler()->ProcessEvent(e);
    };
    send(wxEVT_LEFT_DOWN, onStaff(c, "brow.left.y", 1.0, first.value), true);
    send(wxEVT_MOTION, onStaff(c, "brow.left.y", 1.3, first.value), true);
    send(wxEVT_LEFT_UP, onStaff(c, "brow.left.y", 1.6, first.value), false);
    REQUIRE(knots(c, "brow.left.y").size() == 1);
    CHECK(knots(c, "brow.left.y")[0].time == Approx(1.6).margin(1e-9)); // 300 px a second: 1.6 s is 90 px on, 40 ms a frame
    CHECK(knots(c, "brow.left.y")[0].value == first.value);
    CHECK(c->document().undoDescription() == "Move a knot");
}

TEST_CASE("score: a click on a staff adds a knot, a drag moves it snapped to frames, one undo takes the drag back, the saved file reads back") {
    Studio s(repertoire / "faces/default.ctface");
    ScoreCanvas* c = showScore(s, s.frame->score()->newAnimation());
    wxUIActionSimulator sim;
    click(sim, onStaff(c, "brow.left.y", 1.0, 0.5));
    REQUIRE(knots(c, "brow.left.y").size() == 1);
    const Knot first = knots(c, "brow.left.y")[0];
    CHECK(first.time == 1.0); // snapped to the nearest frame (25 fps)
    // Within two pixels of where it was clicked (the pointer may land a pixel off), in round numbers.
    const score::Staff* staff = c->layout().staffOf("brow.left.y");
    const double pixel = 2.0 / (staff->area.height - 14);
    CHECK(first.value == Approx(0.5).margin(2 * pixel));
    CHECK(std::fabs(first.value * 10 - std::round(first.value * 10)) < 1e-9); // a pixel here is 0.1 or more: tenths
    click(sim, onStaff(c, "brow.left.y", 2.0, -0.5));
    REQUIRE(knots(c, "brow.left.y").size() == 2);
    CHECK(c->document().undoDescription() == "Add a knot to brow.left.y at 2 s");

    // Drag the first knot 0.6 s later (15 frames) and up, in several mouse moves.
    dragTo(sim, onStaff(c, "brow.left.y", 1.0, first.value), onStaff(c, "brow.left.y", 1.6, 0.8));
    REQUIRE(knots(c, "brow.left.y").size() == 2);
    const Knot moved = knots(c, "brow.left.y")[0];
    CHECK(moved.time == Approx(1.6).margin(1e-9)); // on a frame
    CHECK(std::fabs(moved.time * 25 - std::round(moved.time * 25)) < 1e-9);
    CHECK(moved.value == Approx(0.8).margin(2 * pixel));
    CHECK(c->document().undoDescription() == "Move a knot");
    c->undo();
    CHECK(knots(c, "brow.left.y")[0] == first); // every mouse move of the drag, undone at once
    c->redo();
    CHECK(knots(c, "brow.left.y")[0] == moved);

    // Delete with the key, with the score focused.
    c->SetFocus();
    settle(50);
    click(sim, onStaff(c, "brow.left.y", 2.0, -0.5)); // selects the second knot
    sim.Char(WXK_DELETE);
    settle(100);
    CHECK(knots(c, "brow.left.y") == std::vector<Knot>{moved});

    const fs::path out = test::outputDir() / "gui-score-knots.ctanim";
    REQUIRE(s.frame->score()->saveAs(c, out));
    CHECK_FALSE(c->document().modified());
    CHECK(loadAnimationFile(out) == c->document().content());
    CHECK(loadAnimation(out).find("brow.left.y")->knots == std::vector<Knot>{moved});
}

TEST_CASE("score: a slice dragged across two staves runs an operator from the dialog its schema makes") {
    Studio s(repertoire / "faces/default.ctface");
    ScoreCanvas* c = showScore(s, s.frame->score()->openAnimation(repertoire / "animations/default.ctanim"));
    const Animation before = c->document().animation();
    wxUIActionSimulator sim;
    // A rubber band from 1.5 s low on the left brow's staff to 3.5 s low on the right brow's.
    dragTo(sim, onStaff(c, "brow.left.y", 1.5, -0.9), onStaff(c, "brow.right.y", 3.5, -0.9));
    REQUIRE(c->slice());
    CHECK(c->slice()->first == Approx(1.5).margin(0.021));
    CHECK(c->slice()->second == Approx(3.5).margin(0.021));
    CHECK(c->sliceChannels() == std::vector<std::string>{"brow.left.y", "brow.right.y"});

    // The dialog made from value-scale's schema: its factor field set to 0.5, then OK.
    bool answered = false;
    wxTheApp->CallAfter([&] {
        settle(200);
        auto* dialog = dynamic_cast<wxDialog*>(wxWindow::FindWindowByName("operator-value-scale"));
        REQUIRE(dialog != nullptr);
        auto* factor = dynamic_cast<wxTextCtrl*>(dialog->FindWindow("factor"));
        REQUIRE(factor != nullptr);
        factor->SetValue("0.5");
        answered = true;
        dialog->EndModal(wxID_OK);
    });
    c->runOperatorDialog("value-scale");
    CHECK(answered);
    CHECK(c->document().undoDescription().rfind("Value scale", 0) == 0);
    // Inside the slice the brows go half as far from the neutral (0); outside and on other staves nothing changes.
    const Animation& after = c->document().animation();
    for (const char* p : {"brow.left.y", "brow.right.y"}) {
        INFO(p);
        CHECK(after.find(p)->valueAt(2.5, 0) == Approx(0.5 * before.find(p)->valueAt(2.5, 0)));
        CHECK(after.find(p)->valueAt(1.0, 0) == before.find(p)->valueAt(1.0, 0));
        CHECK(after.find(p)->valueAt(5.0, 0) == before.find(p)->valueAt(5.0, 0));
    }
    CHECK(*after.find("mouth.smile") == *before.find("mouth.smile"));
}

TEST_CASE("score: a slice copied in one tab pastes mirrored into another, with the keys") {
    Studio s(repertoire / "faces/default.ctface");
    ScorePanel* panel = s.frame->score();
    ScoreCanvas* a = showScore(s, panel->openAnimation(repertoire / "animations/default.ctanim"));
    wxUIActionSimulator sim;
    // The left brow's rise and fall, 1.5–3.5 s, on its staff alone.
    dragTo(sim, onStaff(a, "brow.left.y", 1.5, -0.95), onStaff(a, "brow.left.y", 3.5, -0.5));
    REQUIRE(a->sliceChannels() == std::vector<std::string>{"brow.left.y"});
    sim.Char('c', wxMOD_CONTROL);
    settle(100);
    REQUIRE(panel->clip.find("brow.left.y") != nullptr);

    ScoreCanvas* b = showScore(s, panel->newAnimation());
    REQUIRE(panel->current() == b);
    click(sim, onRuler(b, 0.6)); // the cursor, on frame 15: where the paste goes
    CHECK(b->cursor() == Approx(0.6).margin(1e-12));
    sim.Char('v', wxMOD_CONTROL | wxMOD_SHIFT);
    settle(100);
    INFO(b->lastError);
    const Channel* right = b->document().animation().find("brow.right.y");
    REQUIRE(right != nullptr);
    CHECK(b->document().animation().find("brow.left.y") == nullptr);
    // What was at t0 + x s on the left brow is at 0.6 + x s on the right one (t0: the slice's
    // start, 1.5 s snapped to a frame).
    const double t0 = a->slice()->first;
    const Channel& left = *a->document().animation().find("brow.left.y");
    for (double x : {0.0, 0.3, 0.6, 1.0, 1.4, 1.8}) CHECK(right->valueAt(b->cursor() + x, 0) == Approx(left.valueAt(t0 + x, 0)));
    CHECK(a->document().canUndo() == false); // copying changed nothing there
    b->undo();
    CHECK(b->document().animation().find("brow.right.y") == nullptr);
}

TEST_CASE("score: moving the cursor poses the face in the Face Editor's canvas") {
    Studio s(repertoire / "faces/default.ctface");
    ScoreCanvas* c = showScore(s, s.frame->score()->openAnimation(repertoire / "animations/default.ctanim"));
    wxUIActionSimulator sim;
    click(sim, onRuler(c, 0.2));
    const wxImage open = s.frame->canvas()->snapshot(300, 375);
    // The eyes are shut at 1.08 s (default.ctanim); the cursor lands on the frame nearest the click.
    click(sim, onRuler(c, 1.08));
    CHECK(c->cursor() == Approx(1.08).margin(1e-9));
    CHECK(s.state.testMode);
    CHECK(s.state.testValues.at("eye.left.open") == Approx(0));
    const wxImage shut = s.frame->canvas()->snapshot(300, 375);
    long differing = 0;
    for (int y = 0; y < 375; ++y)
        for (int x = 0; x < 300; ++x)
            if (open.GetRed(x, y) != shut.GetRed(x, y) || open.GetGreen(x, y) != shut.GetGreen(x, y)) ++differing;
    CHECK(differing > 200); // the eyelids drew over the eyes
    // The arrow keys step a frame.
    c->SetFocus();
    settle(50);
    sim.Char(WXK_RIGHT);
    settle(80);
    CHECK(c->cursor() == Approx(1.12).margin(1e-9));
    CHECK(s.state.testValues.at("eye.left.open") == Approx(c->document().animation().find("eye.left.open")->valueAt(1.12, 1)));
}

TEST_CASE("score: playing a slice advances the cursor through it in real time, the face following") {
    Studio s(repertoire / "faces/default.ctface");
    ScorePanel* panel = s.frame->score();
    ScoreCanvas* c = showScore(s, panel->openAnimation(repertoire / "animations/default.ctanim"));
    c->setSlice(0.8, 1.6, {}); // the first blink, 1–1.2 s
    std::vector<double> seen;
    c->onCursor = [&, previous = c->onCursor](double t) {
        seen.push_back(t);
        previous(t);
    };
    const auto started = std::chrono::steady_clock::now();
    panel->play(true);
    CHECK(panel->playing());
    settle(500);
    const double during = c->cursor();
    // Where the wall clock says, within a few frames (a busy machine makes settle() longer).
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    settle(700); // past the slice's end: playing stops there
    CHECK_FALSE(panel->playing());
    REQUIRE(seen.size() >= 10); // many frames, not a jump
    CHECK(seen.front() == Approx(0.8).margin(0.05));
    CHECK(std::is_sorted(seen.begin(), seen.end()));
    CHECK(during > 0.9);
    CHECK(during <= std::min(1.6, 0.8 + elapsed) + 1e-9);
    CHECK(during >= std::min(1.6, 0.8 + elapsed) - 0.25);
    CHECK(c->cursor() == Approx(1.6).margin(1e-9));
    CHECK(s.state.testValues.at("eye.left.open") == Approx(1)); // the blink is over at 1.6 s
    // Looping at 2×: still going after twice the slice's length.
    panel->setLoop(true);
    panel->setRate(2);
    panel->play(true);
    settle(1000);
    CHECK(panel->playing());
    CHECK(c->cursor() >= 0.8);
    CHECK(c->cursor() <= 1.6);
    panel->pause();
    CHECK_FALSE(panel->playing());
}

TEST_CASE("score: a lip-sync file's mouth track makes the face's mouth speak, in one undoable step") {
    const fs::path realdata = CHARTOON_REALDATA_DIR;
    REQUIRE(fs::exists(realdata)); // CI always has ../shared
    Studio s(repertoire / "productions/nine-faces/faces/sunny.ctface");
    ScorePanel* panel = s.frame->score();
    ScoreCanvas* c = showScore(s, panel->newAnimation());
    std::string status;
    panel->onStatus = [&](const std::string& m) { status = m; };
    REQUIRE(panel->importLabels(realdata / "papagayo-pgo/example1.pgo"));
    REQUIRE(panel->lipsync());
    CHECK(c->lastError.empty());
    CHECK_THAT(status, Catch::Contains("the mouth speaks the track 'mouth' on 3 channels"));
    CHECK(c->document().undoDescription() == "Lip-sync from 'mouth'");
    const auto& tracks = c->document().labels();
    const auto mouth = std::find_if(tracks.begin(), tracks.end(), [](const LabelTrack& t) { return t.name == "mouth"; });
    REQUIRE(mouth != tracks.end());
    // Where the file says C, the mouth is the repertoire's C (open 0.42), held between blends.
    int checked = 0;
    for (const Label& l : mouth->labels)
        if (l.text == "C" && l.end - l.start >= 0.1) {
            CHECK(c->document().animation().find("mouth.open")->valueAt((l.start + l.end) / 2, 0) == Approx(0.42));
            ++checked;
        }
    CHECK(checked > 0);
    c->document().undo();
    CHECK_FALSE(c->document().animation().find("mouth.open"));
    // A track of words says why it cannot.
    const auto words = std::find_if(tracks.begin(), tracks.end(), [](const LabelTrack& t) { return t.name == "words"; });
    REQUIRE(words != tracks.end());
    CHECK_FALSE(panel->lipsync(static_cast<std::size_t>(words - tracks.begin())));
    CHECK_THAT(c->lastError, Catch::Contains("names no mouth shape or phoneme"));
}

TEST_CASE("score: a new face is white as the canvas shows it, and a new animation opens showing its first 5 s") {
    Studio s(fs::path{}); // File ▸ New
    // Exported, a face with no background is drawn over black in a video: new faces have one.
    REQUIRE(s.state.document().face().background);
    CHECK(*s.state.document().face().background == (Colour{255, 255, 255, 255}));
    ScorePanel* panel = s.frame->score();
    ScoreCanvas* c = panel->newAnimation();
    REQUIRE(c);
    s.frame->showScore();
    settle(300);
    const score::ScoreLayout L = c->layout();
    CHECK(c->view().timeStart == 0);
    CHECK(L.timeAt(L.staves().x + L.staves().width - 20) == Approx(5).margin(0.05));
}

TEST_CASE("score: a face whose mouth the shapes do not fit is offered their parameters, or a map of its own; cancelling changes nothing") {
    const fs::path realdata = CHARTOON_REALDATA_DIR;
    REQUIRE(fs::exists(realdata)); // CI always has ../shared
    const fs::path pgo = realdata / "papagayo-pgo/example1.pgo";
    // Where the file says C for a tenth of a second or more, the middle of it.
    auto middlesOf = [](ScoreCanvas* c, const std::string& shape) {
        std::vector<double> out;
        for (const auto& t : c->document().labels())
            if (t.name == "mouth")
                for (const Label& l : t.labels)
                    if (l.text == shape && l.end - l.start >= 0.1) out.push_back((l.start + l.end) / 2);
        return out;
    };
    {
        Studio s(repertoire / "faces/bases/round-head.ctface"); // a bare head: no mouth at all
        ScorePanel* panel = s.frame->score();
        ScoreCanvas* c = showScore(s, panel->newAnimation());
        REQUIRE(panel->importLabels(pgo));
        std::vector<std::string> asked;
        panel->askMouth = [&](const std::string& why) {
            asked.push_back(why);
            return std::pair{ScorePanel::MouthChoice::Cancel, fs::path()};
        };
        const auto before = s.state.document().face().profile.size();
        CHECK_FALSE(panel->lipsync());
        REQUIRE(asked.size() == 1);
        CHECK_THAT(asked[0], Catch::Contains("none of the parameters the mouth shapes drive") && Catch::Contains("mouth.open"));
        CHECK(s.state.document().face().profile.size() == before);
        CHECK_FALSE(c->document().animation().find("mouth.open"));

        panel->askMouth = [](const std::string&) { return std::pair{ScorePanel::MouthChoice::AddParameters, fs::path()}; };
        REQUIRE(panel->lipsync());
        const Profile& p = s.state.document().face().profile;
        REQUIRE(p.find("mouth.open"));
        REQUIRE(p.find("mouth.wide"));
        REQUIRE(p.find("mouth.upper"));
        // The ranges the repertoire's mouths give them: the width rounds below 0.
        CHECK(p.find("mouth.wide")->min == -1);
        CHECK(p.find("mouth.open")->min == 0);
        CHECK(p.find("mouth.open")->group == "mouth");
        CHECK(s.state.document().history().undoDescription() == "Add the mouth's parameters");
        const auto cs = middlesOf(c, "C");
        REQUIRE_FALSE(cs.empty());
        for (double t : cs) CHECK(c->document().animation().find("mouth.open")->valueAt(t, 0) == Approx(0.42));
    }
    {
        Studio s(repertoire / "faces/bases/round-head.ctface");
        ScorePanel* panel = s.frame->score();
        ScoreCanvas* c = showScore(s, panel->newAnimation());
        REQUIRE(panel->importLabels(pgo));
        REQUIRE(s.state.run([&] { core::addParameter(s.state.document(), Parameter{"jaw", "Jaw", "mouth", 0, 0, 1}); }));
        const fs::path map = test::outputDir() / "jaw-visemes.ctmap";
        test::writeFile(map, R"(<?xml version="1.0"?>
<chartoon-map format="1" name="Visemes → jaw">
  <parameter id="jaw" expr="0.2 * viseme.B + 0.4 * viseme.C + 0.9 * viseme.D"/>
</chartoon-map>
)");
        int asked = 0;
        panel->askMouth = [&](const std::string&) {
            ++asked;
            return std::pair{ScorePanel::MouthChoice::UseMap, map};
        };
        REQUIRE(panel->lipsync());
        CHECK(c->lastError.empty());
        const auto cs = middlesOf(c, "C");
        REQUIRE_FALSE(cs.empty());
        for (double t : cs) CHECK(c->document().animation().find("jaw")->valueAt(t, 0) == Approx(0.4));
        CHECK_FALSE(c->document().animation().find("mouth.open"));
        // The map chosen is kept for the face: a second lip-sync does not ask again.
        c->document().undo();
        REQUIRE(panel->lipsync());
        CHECK(asked == 1);
    }
}

TEST_CASE("score: Labels, From the sound lip-syncs the animation's speech, aligned to its words, in one undoable step") {
    const fs::path realdata = CHARTOON_REALDATA_DIR;
    REQUIRE(fs::exists(realdata)); // CI always has ../shared
    Studio s(repertoire / "faces/default.ctface");
    ScorePanel* panel = s.frame->score();
    ScoreCanvas* c = showScore(s, panel->newAnimation());
    std::string status;
    panel->onStatus = [&](const std::string& m) { status = m; };
    // No sound yet: said, nothing changed.
    CHECK_FALSE(panel->lipsyncFromSound("", true));
    CHECK_THAT(panel->lastError, Catch::Contains("no sound to lip-sync"));
    REQUIRE(panel->setSound(realdata / "papagayo-pgo/example1.wav"));
    REQUIRE(panel->lipsyncFromSound("Short term treasury bills fell slightly.", true));
    CHECK_THAT(status, Catch::Contains("the mouth speaks example1.wav on 3 channels") && Catch::Contains("aligned to the words"));
    const auto& tracks = c->document().labels();
    REQUIRE(tracks.size() == 2);
    CHECK(tracks[0].name == "phonemes");
    CHECK(tracks[1].name == "mouth");
    // The words' phonemes as the dictionary says them: "short" begins SH AO R T.
    REQUIRE(tracks[0].labels.size() >= 4);
    CHECK(tracks[0].labels[0].text == "SH");
    // The speech is 3 s long; the mouth moves within it and rests after it.
    const Channel* open = c->document().animation().find("mouth.open");
    REQUIRE(open);
    double most = 0;
    for (const Knot& k : open->knots) most = std::max(most, k.value);
    CHECK(most >= 0.35);
    CHECK(open->knots.back().time <= 3.2);
    // One step: undone, the tracks go with the motion.
    CHECK(c->document().undoDescription() == "Lip-sync from 'mouth'");
    REQUIRE(c->document().undo());
    CHECK(c->document().labels().empty());
    CHECK_FALSE(c->document().animation().find("mouth.open"));
}

TEST_CASE("score: a Rhubarb file becomes a label track, a label is dragged and renamed, the sound's outline drawn") {
    const fs::path realdata = CHARTOON_REALDATA_DIR;
    REQUIRE(fs::exists(realdata)); // CI always has ../shared
    Studio s(repertoire / "faces/default.ctface");
    ScorePanel* panel = s.frame->score();
    ScoreCanvas* c = showScore(s, panel->newAnimation());
    REQUIRE(panel->importLabels(realdata / "rhubarb-official-readme-examples/hi.tsv"));
    REQUIRE(c->document().labels().size() == 1);
    const auto shapes = c->document().labels()[0].labels;
    REQUIRE(shapes.size() >= 3);
    CHECK(shapes[1].text == "D"); // 0.05–0.27 s
    REQUIRE(panel->setSound(realdata / "papagayo-pgo/example1.wav"));
    settle(100);
    REQUIRE(c->layout().wave().height > 0);
    CHECK(c->lastError.empty());
    // The wave's strip has the outline's colour in it somewhere.
    const wxImage shot = c->snapshot();
    const auto wave = c->layout().wave();
    int inked = 0;
    for (int x = wave.x; x < wave.right(); ++x)
        for (int y = wave.y; y < wave.bottom(); ++y)
            if (shot.GetBlue(x, y) > shot.GetRed(x, y) + 40) ++inked;
    CHECK(inked > 100);

    // Drag the label C (0.27–0.31 s, narrow at 300 px/s) by its middle 0.2 s later.
    c->view().pixelsPerSecond = 600;
    c->Refresh();
    settle(100);
    const auto L = c->layout();
    const int rowY = L.labelRows()[0].area.y + L.labelRows()[0].area.height / 2;
    const auto x = [&](double t) { return static_cast<int>(std::lround(c->layout().xAt(t))); };
    wxUIActionSimulator sim;
    // D (0.05–0.27) dragged by its middle 0.2 s later: C (0.27–0.31) is in its way, and labels
    // of one track never overlap, so it stays, and nothing is recorded.
    dragTo(sim, c->ClientToScreen(wxPoint(x(0.16), rowY)), c->ClientToScreen(wxPoint(x(0.36), rowY)));
    // The track as it is now: every edit replaces the labels.
    auto labelD = [&]() -> const Label* {
        for (const Label& l : c->document().labels()[0].labels)
            if (l.text == "D") return &l;
        return nullptr;
    };
    REQUIRE(labelD());
    CHECK(labelD()->start == Approx(0.05).margin(1e-9));
    CHECK(c->document().undoDescription() == "Sound example1.wav");
    // With C gone, the same drag moves D as a whole until B (0.31 s) stops it: 0.09–0.31.
    const auto& track0 = c->document().labels()[0].labels;
    const auto labelC = std::find_if(track0.begin(), track0.end(), [](const Label& l) { return l.text == "C"; });
    REQUIRE(labelC != track0.end());
    core::deleteLabels(c->document(), {{0, static_cast<std::size_t>(labelC - track0.begin())}});
    c->Refresh();
    settle(100);
    dragTo(sim, c->ClientToScreen(wxPoint(x(0.16), rowY)), c->ClientToScreen(wxPoint(x(0.36), rowY)));
    const Label* d = labelD();
    REQUIRE(d);
    // Exactly: saved as 0.09, not 0.09000000000000001.
    CHECK(d->start == 0.09);
    CHECK(d->end == 0.31);
    CHECK(c->document().undoDescription() == "Move label 'D'");
    // Double-click renames it (the question answered here).
    c->askText = [](const std::string&, const std::string& initial) -> std::optional<std::string> { return initial + "!"; };
    sim.MouseMove(c->ClientToScreen(wxPoint(x(0.255), rowY))); // where D lies alone, before C (0.27 s)
    settle(40);
    sim.MouseDblClick();
    settle(150);
    CHECK(std::any_of(c->document().labels()[0].labels.begin(), c->document().labels()[0].labels.end(), [](const Label& l) { return l.text == "D!"; }));
    // Saved with the animation, the labels and the sound come back.
    const fs::path out = test::outputDir() / "gui-score-labels.ctanim";
    REQUIRE(panel->saveAs(c, out));
    const AnimationFile back = loadAnimationFile(out);
    CHECK(back.labels == c->document().labels());
    CHECK(back.audio == (realdata / "papagayo-pgo/example1.wav").lexically_normal());
    CHECK_FALSE(panel->setSound(repertoire / "faces/default.ctface")); // not a sound: refused, nothing changed
    CHECK(c->document().audio() == back.audio);

    // No knot after 0.47 s, yet playing goes on to the sentence's end (2.9 s).
    c->setCursor(2.3);
    panel->setRate(2);
    panel->play();
    settle(250);
    CHECK(c->cursor() > 2.4);
    panel->pause();
}

TEST_CASE("score: an animation's edits outlive a crash: autosaved, offered when it is opened again, unsaved until saved") {
    const fs::path file = test::outputDir() / "gui-recover.ctanim";
    fs::copy_file(repertoire / "animations/default.ctanim", file, fs::copy_options::overwrite_existing);
    fs::last_write_time(file, fs::file_time_type::clock::now() - std::chrono::hours(1));
    fs::path copy;
    {
        Studio s(repertoire / "faces/default.ctface");
        ScorePanel* panel = s.frame->score();
        ScoreCanvas* c = showScore(s, panel->openAnimation(file));
        REQUIRE(c->run([&] { core::addKnot(c->document(), c->profile(), "cheeks.blush", {0.5, 0.75}); }));
        panel->autosaveNow();
        copy = panel->autosaveFile(c);
        REQUIRE(fs::exists(copy));
        // The studio goes away without saving or asking, as in a crash.
    }
    std::vector<std::string> asked;
    Studio s(repertoire / "faces/default.ctface", [&](const std::string& q, const std::string&, long) {
        asked.push_back(q);
        return wxYES;
    });
    ScorePanel* panel = s.frame->score();
    ScoreCanvas* c = showScore(s, panel->openAnimation(file));
    REQUIRE(asked.size() == 1);
    CHECK_THAT(asked[0], Catch::Contains("autosaved copy of gui-recover.ctanim is newer"));
    REQUIRE(c->document().animation().find("cheeks.blush"));
    const auto& blush = c->document().animation().find("cheeks.blush")->knots;
    CHECK(std::find(blush.begin(), blush.end(), Knot{0.5, 0.75}) != blush.end());
    CHECK(c->document().modified());
    CHECK(c->document().file() == file);
    REQUIRE(panel->save(c));
    CHECK_FALSE(fs::exists(copy));
    const auto saved = loadAnimation(file).find("cheeks.blush")->knots;
    CHECK(std::find(saved.begin(), saved.end(), Knot{0.5, 0.75}) != saved.end());
}

namespace {

// The whole virtual display, when CHARTOON_SCREENSHOTS names a folder (for the docs).
void screenshot(const std::string& name) {
    const char* dir = std::getenv("CHARTOON_SCREENSHOTS");
    const char* display = std::getenv("DISPLAY");
    if (!dir || !display) return;
    settle(300);
    const std::string cmd = "ffmpeg -loglevel error -y -f x11grab -video_size 1400x900 -i " + std::string(display) + " -frames:v 1 '" +
                            (fs::path(dir) / (name + ".png")).string() + "'";
    CHECK(std::system(cmd.c_str()) == 0);
}

} // namespace

TEST_CASE("score: the paper's example made in the studio — a blink, raised brows, a smile, a sentence's labels, the left brow copied mirrored, a slice sped up — plays, saves, and renders as it played") {
    const fs::path realdata = CHARTOON_REALDATA_DIR;
    REQUIRE(fs::exists(realdata)); // CI always has ../shared
    Studio s(repertoire / "faces/default.ctface");
    s.frame->SetSize(1400, 900);
    ScorePanel* panel = s.frame->score();
    ScoreCanvas* c = showScore(s, panel->newAnimation());
    wxUIActionSimulator sim;
    // The blink and the left brow by clicks on their staves (snapped to frames), the rest typed exactly.
    reveal(c, "eye.left.open");
    for (const auto& [t, v] : std::vector<std::pair<double, double>>{{0, 1}, {1, 1}, {1.08, 0}, {1.2, 1}})
        click(sim, onStaff(c, "eye.left.open", t, v));
    c->view().scrollY = 0;
    REQUIRE(knots(c, "eye.left.open").size() == 4);
    CHECK(knots(c, "eye.left.open")[2].time == Approx(1.08).margin(1e-9));
    REQUIRE(c->run([&] {
        for (const auto& k : std::vector<Knot>{{0, 1}, {1, 1}, {1.08, 0}, {1.2, 1}}) core::addKnot(c->document(), c->profile(), "eye.right.open", k);
        for (const auto& k : std::vector<Knot>{{0, 0}, {1.6, 0}, {1.9, 0.8}, {2.6, 0.8}, {3, 0}}) core::addKnot(c->document(), c->profile(), "brow.left.y", k);
        for (const auto& k : std::vector<Knot>{{0, 0}, {0.5, 0}, {1.2, 0.7}, {3.2, 0.7}, {3.6, 0}}) core::addKnot(c->document(), c->profile(), "mouth.smile", k);
    }));
    // The spoken sentence: its sound and its words and phonemes.
    REQUIRE(panel->setSound(realdata / "papagayo-pgo/example1.wav"));
    REQUIRE(panel->importLabels(realdata / "papagayo-pgo/example1.pgo"));
    CHECK(c->document().labels().size() >= 2);
    // The left brow's motion copied, pasted mirrored onto the right brow at the same time.
    c->setSlice(1.6, 3, {"brow.left.y"});
    c->SetFocus();
    settle(50);
    sim.Char('c', wxMOD_CONTROL);
    settle(60);
    c->clearSlice();
    c->setCursor(1.6);
    sim.Char('v', wxMOD_CONTROL | wxMOD_SHIFT);
    settle(100);
    REQUIRE(c->document().animation().find("brow.right.y"));
    for (double t : {1.7, 2.0, 2.8}) CHECK(c->document().animation().find("brow.right.y")->valueAt(t, 0) == Approx(c->document().animation().find("brow.left.y")->valueAt(t, 0)));
    // The smile's rise, 0.5–1.2 s, sped up twice: the slice on every staff, time-scale by ½.
    c->setSlice(0.5, 1.2, {"mouth.smile"});
    REQUIRE(c->applyOperator("time-scale", {{"factor", "0.5"}}));
    CHECK(c->document().animation().find("mouth.smile")->valueAt(0.85, 0) == Approx(0.7)); // up by 0.85 s now, not 1.2 s
    c->fitAll();
    c->view().valueZoom = 1;
    c->setCursor(1.9);
    screenshot("animation-editor-paper-example");
    reveal(c, "brow.left.y");
    c->selectKnots({{"brow.right.y", 2}});
    screenshot("animation-editor-staves");
    c->selectKnots({});
    c->view().scrollY = 0;
    c->view().valueZoom = 0.62;

    // Played: the cursor runs and the face follows.
    panel->play();
    settle(800);
    CHECK(c->cursor() > 0.5);
    panel->pause();
    const fs::path out = test::outputDir() / "gui-paper-example.ctanim";
    REQUIRE(panel->saveAs(c, out));

    // chartoon renders the saved file as the studio showed it: frames at 1.08 s (the blink),
    // 1.9 s (the brows up) and 3.12 s (the smile going, 0.35 s earlier than made: sped up).
    const fs::path frames = test::outputDir() / "gui-paper-frames";
    fs::remove_all(frames);
    fs::create_directories(frames);
    const auto r = test::runChartoon("render '" + (repertoire / "faces/default.ctface").string() + "' -a '" + out.string() + "' --fps 25 -o '" +
                                     (frames / "f_%03d.png").string() + "'");
    INFO(r.err);
    REQUIRE(r.status == 0);
    auto& o = s.frame->canvas()->overlay();
    o.ranges = o.skeletons = o.pointKinds = false;
    s.frame->canvas()->fit();
    for (int frame : {27, 47, 78}) {
        INFO("frame " << frame);
        c->setCursor(frame / 25.0);
        settle(60);
        const wxImage shown = s.frame->canvas()->snapshot(420, 520).GetSubImage(wxRect(10, 10, 400, 500));
        const fs::path shownFile = test::outputDir() / ("gui-paper-shown-" + std::to_string(frame) + ".png");
        shown.SaveFile(wxString(shownFile.string()), wxBITMAP_TYPE_PNG);
        char name[32];
        std::snprintf(name, sizeof name, "f_%03d.png", frame);
        const auto d = test::compareImages(RasterCanvas::readPng(shownFile), RasterCanvas::readPng(frames / name), 3,
                                           test::outputDir() / ("gui-paper-diff-" + std::to_string(frame) + ".png"));
        CHECK_FALSE(d.sizeMismatch);
        CHECK(d.differing <= 50);
    }
    // The Export menu's two: a movie script at 10 fps, a video with the sound (quietly: no progress dialog in a test).
    const fs::path script = test::outputDir() / "gui-paper-example.ctmovie", video10 = test::outputDir() / "gui-paper-export.mp4";
    REQUIRE(panel->exportMovieScript(script, 10));
    const MovieScript ms = readMovieScript(test::readFile(script), script.string());
    CHECK(ms.fps == 10);
    CHECK(ms.frames() == 1 + static_cast<std::size_t>(std::floor(c->document().animation().duration() * 10 + 1e-9)));
    // Frame 11 is 1.1 s, in the blink: the animation's value there, whatever the clicks made it.
    CHECK(ms.rows[11][static_cast<std::size_t>(ms.column("eye.left.open"))] == Approx(c->document().animation().find("eye.left.open")->valueAt(1.1, 1)));
    CHECK(ms.rows[11][static_cast<std::size_t>(ms.column("eye.left.open"))] < 0.5);
    REQUIRE(panel->exportVideo(video10, 25, true));
    CHECK(fs::file_size(video10) > 1000);
    // And the video chartoon renders of it has the sentence's sound.
    const auto video = test::runChartoon("render '" + (repertoire / "faces/default.ctface").string() + "' -a '" + out.string() + "' --size 200x250 -o '" +
                                         (test::outputDir() / "gui-paper-example.mp4").string() + "'");
    CHECK(video.status == 0);
    CHECK_THAT(video.out, Catch::Contains("with sound from"));
}

TEST_CASE("score: closing an animation with unsaved changes asks; No throws them away, Cancel keeps the tab") {
    std::vector<std::string> asked;
    int answer = wxCANCEL;
    Studio s(repertoire / "faces/default.ctface", [&](const std::string& q, const std::string&, long) {
        asked.push_back(q);
        return answer;
    });
    ScorePanel* panel = s.frame->score();
    ScoreCanvas* c = showScore(s, panel->newAnimation());
    REQUIRE(c->run([&] { core::addKnot(c->document(), c->profile(), "mouth.open", {1, 0.5}); }));
    CHECK_FALSE(panel->close(c));
    CHECK(panel->count() == 1);
    REQUIRE(asked.size() == 1);
    CHECK_THAT(asked[0], Catch::Contains("has unsaved changes"));
    answer = wxNO;
    CHECK(panel->close(c));
    CHECK(panel->count() == 0);
    // An unchanged one closes without asking.
    panel->openAnimation(repertoire / "animations/default.ctanim");
    CHECK(panel->close(panel->current()));
    CHECK(asked.size() == 2);
}

TEST_CASE("score: closing the last animation returns the face to where the editor had it") {
    Studio s(repertoire / "faces/default.ctface");
    ScorePanel* panel = s.frame->score();
    // At neutral, outside Test Mode: the score's cursor poses the face (the smile at 1 s is 1).
    ScoreCanvas* c = showScore(s, panel->openAnimation(repertoire / "animations/default.ctanim"));
    c->setCursor(1.5);
    settle(100);
    REQUIRE(s.state.testMode);
    REQUIRE(s.state.values().get("mouth.smile") > 0.5);
    REQUIRE(panel->close(c));
    settle(100);
    CHECK_FALSE(s.state.testMode);
    CHECK(s.state.values().get("mouth.smile") == 0);
    // In Test Mode with a slider moved: back to that.
    s.state.setTestMode(true);
    s.state.testValues["brow.left.y"] = 0.5;
    s.state.changed(Change::Values);
    c = showScore(s, panel->openAnimation(repertoire / "animations/default.ctanim"));
    c->setCursor(1.5);
    settle(100);
    REQUIRE(s.state.values().get("mouth.smile") > 0.5);
    REQUIRE(panel->close(c));
    settle(100);
    CHECK(s.state.testMode);
    CHECK(s.state.values().get("brow.left.y") == 0.5);
    CHECK(s.state.values().get("mouth.smile") == 0);
}

TEST_CASE("score: an expression inserted at the cursor plays on every part of the face it fits, one undo taking it back") {
    Studio s(repertoire / "faces/round.ctface");
    ScoreCanvas* c = showScore(s, s.frame->score()->newAnimation());
    c->setCursor(1);
    REQUIRE(c->insertExpression(repertoire / "expressions/eyes/blink.ctexpr"));
    CHECK(c->document().undoDescription() == "Insert expression 'blink' at 1 s");
    for (const char* eye : {"left.eye.open", "right.eye.open"}) {
        INFO(eye);
        REQUIRE(c->document().animation().find(eye));
        CHECK(c->document().animation().find(eye)->valueAt(1.07, 1) == Approx(0));
    }
    c->setCursor(1.08);
    CHECK(s.state.testValues.at("left.eye.open") == Approx(0)); // the face shows it at once
    c->undo();
    CHECK(c->document().animation().channels.empty());
    CHECK_FALSE(c->insertExpression(repertoire / "faces/round.ctface")); // not an expression: said, nothing changed
    CHECK_FALSE(c->lastError.empty());
    CHECK_FALSE(c->document().canUndo());
}
