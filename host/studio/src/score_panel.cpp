#include "score_panel.hpp"

#include "autosave_path.hpp"

#include <chartoon/core/commands.hpp>
#include <chartoon/core/express.hpp>
#include <chartoon/core/lipsync.hpp>
#include <chartoon/core/part_library.hpp>
#include <chartoon/core/viseme_map.hpp>
#include <chartoon/error.hpp>
#include <chartoon/mapping/map_file.hpp>
#include <chartoon/movie_script.hpp>
#include <chartoon/player/frame_export.hpp>
#include <chartoon/player/sound_peaks.hpp>
#include <chartoon/player/value_source.hpp>
#include <chartoon/speech/sound_lipsync.hpp>

#include <wx/button.h>
#include <wx/checkbox.h>
#include <wx/choice.h>
#include <wx/filedlg.h>
#include <wx/menu.h>
#include <wx/msgdlg.h>
#include <wx/progdlg.h>
#include <wx/sizer.h>
#include <wx/stattext.h>
#include <wx/textdlg.h>

#include <chrono>
#include <future>

namespace chartoon::studio {

ScorePanel::ScorePanel(wxWindow* parent, StudioState& state) : wxPanel(parent, wxID_ANY), state_(state) {
    SetName("score-panel");
    tabs_ = new wxAuiNotebook(this, wxID_ANY, wxDefaultPosition, wxDefaultSize, wxAUI_NB_TOP | wxAUI_NB_TAB_MOVE | wxAUI_NB_SCROLL_BUTTONS);
    auto* sizer = new wxBoxSizer(wxVERTICAL);
    SetSizer(sizer);
    buildControls();
    sizer->Add(tabs_, 1, wxEXPAND);
    tick_.SetOwner(this);
    grainEnd_.SetOwner(this);
    autosave_.SetOwner(this);
    autosave_.Start(30000);
    Bind(wxEVT_TIMER, [this](wxTimerEvent& e) {
        if (e.GetTimer().GetId() == tick_.GetId()) tick();
        else if (e.GetTimer().GetId() == autosave_.GetId()) autosaveNow();
        else if (playback_.clock && !tick_.IsRunning()) playback_.clock->pause(); // the grain ends
    });
    tabs_->Bind(wxEVT_AUINOTEBOOK_PAGE_CLOSE, [this](wxAuiNotebookEvent& e) {
        e.Veto(); // closed here, after asking
        if (auto* c = canvas(static_cast<std::size_t>(e.GetSelection()))) close(c);
    });
    tabs_->Bind(wxEVT_AUINOTEBOOK_PAGE_CHANGED, [this](wxAuiNotebookEvent&) {
        if (auto* c = current()) preview(c->cursor());
        if (onDocumentChange) onDocumentChange();
        updateControls();
    });
    // The face's profile gives the staves; another face (or an edit of this one) changes it.
    state_.listen([this](int changes) {
        if (!(changes & static_cast<int>(Change::Document)) || !state_.hasDocument()) return;
        for (std::size_t i = 0; i < count(); ++i) canvas(i)->setProfile(&state_.document().face().profile);
    });
}

std::size_t ScorePanel::count() const { return tabs_->GetPageCount(); }

ScoreCanvas* ScorePanel::canvas(std::size_t i) const {
    return i < count() ? static_cast<ScoreCanvas*>(tabs_->GetPage(i)) : nullptr;
}

ScoreCanvas* ScorePanel::current() const {
    const int i = tabs_->GetSelection();
    return i < 0 ? nullptr : canvas(static_cast<std::size_t>(i));
}

void ScorePanel::select(std::size_t i) {
    if (i < count()) tabs_->SetSelection(i);
}

void ScorePanel::showError(const std::string& m) {
    lastError = m;
    if (state_.onError) state_.onError(m);
}

ScoreCanvas* ScorePanel::add(core::AnimationDocument doc) {
    auto* c = new ScoreCanvas(tabs_, state_.registry(), std::move(doc));
    c->clip = &clip;
    if (state_.hasDocument()) c->setProfile(&state_.document().face().profile);
    c->onCursor = [this, c](double t) {
        if (c == current()) preview(t);
    };
    c->onChange = [this, c] {
        updateTab(c);
        if (onEdit) onEdit();
    };
    c->onError = [this](const std::string& m) { showError(m); };
    c->onPlayToggle = [this] { playing() ? pause() : play(); };
    c->onScrub = [this](double t) { grain(t); };
    tabs_->AddPage(c, "", true);
    c->onPointer = [this](const std::string& t) {
        if (onPointer) onPointer(t);
    };
    updateTab(c);
    updateControls();
    c->fitAll();
    return c;
}

void ScorePanel::updateTab(ScoreCanvas* c) {
    if (onDocumentChange) onDocumentChange();
    const int i = tabs_->GetPageIndex(c);
    if (i < 0) return;
    const auto& f = c->document().file();
    tabs_->SetPageText(static_cast<std::size_t>(i), wxString::FromUTF8((c->document().modified() ? "\u2022 " : "") +
                                                                       (f.empty() ? std::string("untitled animation") : f.filename().string())));
}

// The face shows the animation at t: the Face Editor's canvas poses it, as in Test Mode.
void ScorePanel::preview(double t) {
    ScoreCanvas* c = current();
    if (!c || !state_.hasDocument()) return;
    const Profile& profile = state_.document().face().profile;
    ParameterValues v(profile);
    c->document().animation().valuesAt(t, v);
    // Where the editor had the face before a score posed it, for when the last one closes.
    if (!faceBefore_) faceBefore_ = FaceBefore{state_.testMode, state_.testValues};
    if (!state_.testMode) state_.setTestMode(true);
    state_.setValues(v);
    state_.changed(Change::Values);
}

ScoreCanvas* ScorePanel::newAnimation() {
    AnimationFile f;
    f.animation.name = "animation";
    ScoreCanvas* c = add(core::AnimationDocument(std::move(f)));
    // Empty, it would show 10 s at the default zoom: the first seconds of a take are where
    // one starts.
    if (c) c->showFirstSeconds(5);
    return c;
}

ScoreCanvas* ScorePanel::openAnimation(const std::filesystem::path& file) {
    try {
        if (file.extension() == ".ctanim") {
            core::AnimationDocument doc = core::AnimationDocument::open(file);
            // A newer autosaved copy means the last session ended without saving it.
            std::error_code ec;
            const auto copy = autosavePath(file, ".ctanim");
            if (std::filesystem::exists(copy, ec) && std::filesystem::last_write_time(copy, ec) > std::filesystem::last_write_time(file, ec)) {
                const std::string q = "An autosaved copy of " + file.filename().string() +
                                      " is newer than the file: the last session may have ended without saving.\n\nRecover it?";
                const int answer = state_.ask ? state_.ask(q, "Recover", wxYES_NO) : wxMessageBox(wxString::FromUTF8(q), "Recover", wxYES_NO | wxICON_QUESTION, this);
                if (answer == wxYES) {
                    doc = core::AnimationDocument(loadAnimationFile(copy), file);
                    doc.markUnsaved(); // until saved: closing asks, the copy stays till then
                }
            }
            return add(std::move(doc));
        }
        // Anything else an importer reads opens as knots, saved as a new .ctanim.
        ImportedData d = state_.registry().importFile(file);
        AnimationFile f{d.toAnimation(), d.labels, {}};
        auto* c = add(core::AnimationDocument(std::move(f)));
        return c;
    } catch (const Error& e) {
        showError(e.what());
        return nullptr;
    }
}

bool ScorePanel::save(ScoreCanvas* c) {
    if (!c) return false;
    if (c->document().file().empty()) {
        wxFileDialog d(this, "Save animation", "", "animation.ctanim", "CharToon animations (*.ctanim)|*.ctanim", wxFD_SAVE | wxFD_OVERWRITE_PROMPT);
        if (d.ShowModal() != wxID_OK) return false;
        return saveAs(c, d.GetPath().utf8_string());
    }
    return saveAs(c, c->document().file());
}

bool ScorePanel::saveAs(ScoreCanvas* c, const std::filesystem::path& file) {
    const auto previous = autosaveFile(c);
    try {
        c->document().saveAs(file);
    } catch (const Error& e) {
        showError(e.what());
        return false;
    }
    std::error_code ec;
    std::filesystem::remove(previous, ec);
    std::filesystem::remove(autosaveFile(c), ec);
    untitled_.erase(c);
    updateTab(c);
    if (onStatus) onStatus("saved " + file.string());
    return true;
}

int ScorePanel::askToSave(ScoreCanvas* c) {
    const auto& f = c->document().file();
    const std::string message = "The animation " + (f.empty() ? std::string("(untitled)") : f.filename().string()) + " has unsaved changes. Save them?";
    return state_.ask ? state_.ask(message, "Unsaved changes", wxYES_NO | wxCANCEL)
                      : wxMessageBox(wxString::FromUTF8(message), "Unsaved changes", wxYES_NO | wxCANCEL | wxICON_WARNING, this);
}

bool ScorePanel::close(ScoreCanvas* c) {
    if (!c) return false;
    if (playback_.canvas == c) {
        pause();
        playback_ = {};
    }
    if (c->document().modified()) {
        const int answer = askToSave(c);
        if (answer == wxCANCEL) return false;
        if (answer == wxYES && !save(c)) return false;
    }
    std::error_code ec;
    std::filesystem::remove(autosaveFile(c), ec); // saved, or thrown away on purpose
    untitled_.erase(c);
    tabs_->DeletePage(static_cast<std::size_t>(tabs_->GetPageIndex(c)));
    // The last animation closed: the face goes back to where the editor had it (at neutral
    // outside Test Mode, or the sliders' values), not left in the animation's last pose.
    if (count() == 0 && faceBefore_) {
        state_.testValues = faceBefore_->values;
        state_.setTestMode(faceBefore_->testMode);
        state_.changed(Change::Values);
        faceBefore_.reset();
    }
    updateControls();
    if (onDocumentChange) onDocumentChange();
    return true;
}

bool ScorePanel::confirmDiscardAll() {
    for (std::size_t i = 0; i < count(); ++i) {
        ScoreCanvas* c = canvas(i);
        if (!c->document().modified()) continue;
        const int answer = askToSave(c);
        if (answer == wxCANCEL) return false;
        if (answer == wxYES && !save(c)) return false;
        if (answer == wxNO) {
            std::error_code ec;
            std::filesystem::remove(autosaveFile(c), ec); // thrown away on purpose
        }
    }
    return true;
}

} // namespace chartoon::studio

namespace chartoon::studio {

std::filesystem::path ScorePanel::autosaveFile(ScoreCanvas* c) {
    if (!c->document().file().empty()) return autosavePath(c->document().file(), ".ctanim");
    auto [it, added] = untitled_.try_emplace(c, nextUntitled_);
    if (added) ++nextUntitled_;
    return autosavePath({}, ".ctanim", it->second);
}

void ScorePanel::autosaveNow() {
    for (std::size_t i = 0; i < count(); ++i) {
        ScoreCanvas* c = canvas(i);
        if (!c->document().modified()) continue;
        try {
            const auto f = autosaveFile(c);
            std::filesystem::create_directories(f.parent_path());
            saveAnimationFile(c->document().content(), f);
        } catch (const std::exception& e) {
            lastError = std::string("autosave failed: ") + e.what();
        }
    }
}

void ScorePanel::buildControls() {
    auto* bar = new wxBoxSizer(wxHORIZONTAL);
    auto button = [&](const char* name, const wxString& label, std::function<void()> f) {
        auto* b = new wxButton(this, wxID_ANY, label, wxDefaultPosition, wxDefaultSize, wxBU_EXACTFIT);
        b->SetName(name);
        // Then the keys go to the score again (F, Space, Ctrl+Z there).
        b->Bind(wxEVT_BUTTON, [this, f](wxCommandEvent&) {
            f();
            if (auto* c = current()) c->SetFocus();
        });
        controls_.push_back(b);
        bar->Add(b, 0, wxALIGN_CENTER_VERTICAL | wxRIGHT, 4);
        return b;
    };
    playButton_ = button("play", wxString::FromUTF8("\u25B6 Play"), [this] { playing() ? pause() : play(); });
    button("play-slice", "Play slice", [this] { play(true); });
    loopBox_ = new wxCheckBox(this, wxID_ANY, "Loop");
    loopBox_->SetName("loop");
    loopBox_->Bind(wxEVT_CHECKBOX, [this](wxCommandEvent&) {
        setLoop(loopBox_->GetValue());
        if (auto* c = current()) c->SetFocus();
    });
    controls_.push_back(loopBox_);
    bar->Add(loopBox_, 0, wxALIGN_CENTER_VERTICAL | wxRIGHT, 8);
    rateChoice_ = new wxChoice(this, wxID_ANY);
    rateChoice_->SetName("rate");
    for (const char* r : {"\u00BD\u00D7", "1\u00D7", "2\u00D7"}) rateChoice_->Append(wxString::FromUTF8(r));
    rateChoice_->SetSelection(1);
    rateChoice_->Bind(wxEVT_CHOICE, [this](wxCommandEvent&) {
        setRate(rateChoice_->GetSelection() == 0 ? 0.5 : rateChoice_->GetSelection() == 2 ? 2 : 1);
        if (auto* c = current()) c->SetFocus();
    });
    controls_.push_back(rateChoice_);
    bar->Add(rateChoice_, 0, wxALIGN_CENTER_VERTICAL | wxRIGHT, 16);
    button("sound", wxString::FromUTF8("Sound\u2026"), [this] {
        wxFileDialog d(this, "The animation's sound", "", "", "Sounds (*.wav;*.ogg;*.flac)|*.wav;*.ogg;*.flac|Any file|*", wxFD_OPEN | wxFD_FILE_MUST_EXIST);
        if (d.ShowModal() == wxID_OK) setSound(d.GetPath().utf8_string());
    });
    button("labels", wxString::FromUTF8("Labels \u25BE"), [this] {
        ScoreCanvas* c = current();
        if (!c) return;
        wxMenu m;
        m.Append(1, wxString::FromUTF8("Import labels (Audacity, Rhubarb, Papagayo, \u2026)\u2026"));
        m.Append(2, "New label track");
        const bool any = !c->document().labels().empty();
        m.Append(3, wxString::FromUTF8("Export a track as Audacity labels\u2026"))->Enable(any);
        m.Append(4, wxString::FromUTF8("Rename a track\u2026"))->Enable(any);
        m.Append(5, "Remove a track")->Enable(any);
        m.AppendSeparator();
        m.Append(6, wxString::FromUTF8("Lip-sync the mouth from a track"))->Enable(any);
        m.Append(7, wxString::FromUTF8("From the sound\u2026 (lip-sync the speech)"));
        const int chosen = GetPopupMenuSelectionFromUser(m);
        // The track meant: the selected label's, else the first.
        const std::size_t track = c->selectedLabels().empty() ? 0 : c->selectedLabels().front().track;
        if (chosen == 1) {
            wxFileDialog d(this, "Import labels", "", "", "Label and lip-sync files|*.txt;*.tsv;*.json;*.xml;*.pgo|Any file|*", wxFD_OPEN | wxFD_FILE_MUST_EXIST);
            if (d.ShowModal() == wxID_OK) importLabels(d.GetPath().utf8_string());
        } else if (chosen == 2) {
            wxTextEntryDialog d(this, "Name of the new label track:", "Label track", "words");
            if (d.ShowModal() == wxID_OK) c->run([&] { core::addLabelTrack(c->document(), d.GetValue().utf8_string()); });
        } else if (chosen == 3) {
            wxFileDialog d(this, "Export labels", "", c->document().labels()[track].name + ".txt", "Audacity labels (*.txt)|*.txt", wxFD_SAVE | wxFD_OVERWRITE_PROMPT);
            if (d.ShowModal() == wxID_OK) exportLabels(track, d.GetPath().utf8_string());
        } else if (chosen == 4) {
            wxTextEntryDialog d(this, "New name of the track:", "Label track", wxString::FromUTF8(c->document().labels()[track].name));
            if (d.ShowModal() == wxID_OK) c->run([&] { core::renameLabelTrack(c->document(), track, d.GetValue().utf8_string()); });
        } else if (chosen == 5) {
            c->run([&] { core::removeLabelTrack(c->document(), track); });
        } else if (chosen == 6) {
            lipsync(c->selectedLabels().empty() ? std::nullopt : std::optional<std::size_t>(track));
        } else if (chosen == 7) {
            if (c->document().audio().empty()) {
                wxFileDialog d(this, "The speech to lip-sync", "", "", "Sounds (*.wav;*.ogg;*.flac;*.aiff)|*.wav;*.ogg;*.flac;*.aiff|Any file|*",
                               wxFD_OPEN | wxFD_FILE_MUST_EXIST);
                if (d.ShowModal() != wxID_OK || !setSound(d.GetPath().utf8_string())) return;
            }
            wxTextEntryDialog d(this,
                                wxString::FromUTF8("The words spoken, if you know them (English): the phonemes are then aligned to them.\n"
                                                   "Leave it empty to recognise them freely (about three times as long as the speech)."),
                                "Lip-sync from the sound");
            if (d.ShowModal() == wxID_OK) lipsyncFromSound(d.GetValue().utf8_string());
        }
    });
    button("export", wxString::FromUTF8("Export \u25BE"), [this] {
        if (!current()) return;
        wxMenu m;
        m.Append(1, wxString::FromUTF8("Movie script\u2026"));
        m.Append(2, wxString::FromUTF8("Video\u2026"));
        const int chosen = GetPopupMenuSelectionFromUser(m);
        if (chosen == 1) {
            wxTextEntryDialog rate(this, "Frames per second:", "Movie script", "25");
            if (rate.ShowModal() != wxID_OK) return;
            double fps = 0;
            if (!rate.GetValue().ToDouble(&fps) || fps <= 0) return showError("the rate is a number of frames a second, like 25");
            const auto& f = current()->document().file();
            wxFileDialog d(this, "Export a movie script", f.empty() ? wxString() : wxString::FromUTF8(f.parent_path().string()),
                           wxString::FromUTF8((f.empty() ? std::string("animation") : f.stem().string()) + ".ctmovie"), "Movie scripts (*.ctmovie)|*.ctmovie", wxFD_SAVE | wxFD_OVERWRITE_PROMPT);
            if (d.ShowModal() == wxID_OK) exportMovieScript(d.GetPath().utf8_string(), fps);
        } else if (chosen == 2) {
            const auto& f = current()->document().file();
            wxFileDialog d(this, "Export a video", f.empty() ? wxString() : wxString::FromUTF8(f.parent_path().string()),
                           wxString::FromUTF8((f.empty() ? std::string("animation") : f.stem().string()) + ".mp4"),
                           "Videos (*.mp4;*.webm;*.gif)|*.mp4;*.webm;*.gif|Any exporter's file (frame_%04d.png, …)|*", wxFD_SAVE | wxFD_OVERWRITE_PROMPT);
            if (d.ShowModal() == wxID_OK) exportVideo(d.GetPath().utf8_string(), 25);
        }
    });
    hint_ = new wxStaticText(this, wxID_ANY, wxString::FromUTF8("No animation open: Animation \u2192 New animation (Ctrl+Alt+N) or Open animation\u2026"));
    bar->Add(hint_, 0, wxALIGN_CENTER_VERTICAL | wxLEFT, 16);
    // Wide enough for either of its labels.
    playButton_->SetMinSize(wxSize(std::max(playButton_->GetTextExtent(wxString::FromUTF8("\u275A\u275A Pause")).x,
                                            playButton_->GetTextExtent(wxString::FromUTF8("\u25B6 Play")).x) + 24, -1));
    GetSizer()->Add(bar, 0, wxEXPAND | wxALL, 3);
    updateControls();
}

// How long an animation plays and exports: to its last knot, or to the end of its sound when
// that is later (an animation made to a sentence may stop moving before the sentence ends), as
// `chartoon render` does; playing also runs to the last label.
double ScorePanel::lengthOf(ScoreCanvas* c, bool withLabels) {
    double length = c->document().animation().duration();
    const auto& audio = c->document().audio();
    if (!audio.empty()) {
        // Read once per sound: grains while scrubbing ask on every mouse move.
        auto it = soundLengths_.find(audio);
        if (it == soundLengths_.end()) {
            double seconds = 0;
            try {
                seconds = player::soundDuration(audio);
            } catch (const Error&) {
                // Said when the sound was set or drawn; the knots alone give the length.
            }
            it = soundLengths_.emplace(audio, seconds).first;
        }
        length = std::max(length, it->second);
    }
    if (withLabels)
        for (const auto& t : c->document().labels())
            for (const auto& l : t.labels) length = std::max(length, l.end);
    return std::max(length, 0.04);
}

player::PlaybackClock& ScorePanel::clockFor(ScoreCanvas* c) {
    const double duration = lengthOf(c, true);
    if (playback_.canvas != c || playback_.audio != c->document().audio() || !playback_.clock || playback_.clock->duration() != duration) {
        if (playback_.clock) playback_.clock->pause();
        playback_ = {};
        playback_.canvas = c;
        playback_.audio = c->document().audio();
        std::unique_ptr<player::AudioPlayer> sound;
        const double length = duration;
        if (!playback_.audio.empty()) {
            std::string whyNot;
            try {
                sound = player::AudioPlayer::open(playback_.audio, &whyNot);
                if (!sound) showError(whyNot + "; playing silently, on the wall clock");
            } catch (const Error& e) {
                showError(e.what());
            }
        }
        playback_.duration = length;
        playback_.clock = std::make_unique<player::PlaybackClock>(length, std::move(sound));
    }
    playback_.clock->setLoop(loop_);
    playback_.clock->setRate(rate_);
    return *playback_.clock;
}

void ScorePanel::play(bool sliceOnly) {
    ScoreCanvas* c = current();
    if (!c) return;
    player::PlaybackClock& clock = clockFor(c);
    if (sliceOnly) {
        const auto s = c->slice();
        if (!s || s->second <= s->first) return showError("Play slice plays the slice: drag across the ruler or the staves first");
        clock.setSpan(s->first, s->second);
        clock.seek(s->first);
    } else {
        clock.setSpan(0, -1);
        clock.seek(c->cursor() >= clock.duration() - 1e-9 ? 0 : c->cursor());
    }
    clock.play();
    tick_.Start(15);
    tick(); // the cursor at the start at once, not after the first tick
    updateControls();
}

void ScorePanel::pause() {
    tick_.Stop();
    if (playback_.clock) playback_.clock->pause();
    updateControls();
}

bool ScorePanel::playing() const { return tick_.IsRunning() && playback_.clock && playback_.clock->playing(); }

void ScorePanel::setLoop(bool on) {
    loop_ = on;
    if (loopBox_) loopBox_->SetValue(on);
    if (playback_.clock) playback_.clock->setLoop(on);
}

void ScorePanel::setRate(double rate) {
    rate_ = rate;
    if (rateChoice_) rateChoice_->SetSelection(rate == 0.5 ? 0 : rate == 2 ? 2 : 1);
    if (playback_.clock) playback_.clock->setRate(rate);
}

bool ScorePanel::soundHeard() const { return playback_.clock && playback_.clock->hasSound() && rate_ == 1; }

void ScorePanel::tick() {
    if (!playback_.clock || !playback_.canvas) return pause();
    const double t = playback_.clock->time();
    playback_.canvas->setCursor(t);
    if (!playback_.clock->playing()) pause();
}

void ScorePanel::grain(double t) {
    ScoreCanvas* c = current();
    if (!c || playing() || c->document().audio().empty()) return;
    player::PlaybackClock& clock = clockFor(c);
    if (!clock.hasSound()) return;
    clock.setSpan(0, -1);
    clock.seek(t);
    clock.play();
    grainEnd_.StartOnce(70);
}

void ScorePanel::updateControls() {
    if (playButton_) playButton_->SetLabel(wxString::FromUTF8(playing() ? "\u275A\u275A Pause" : "\u25B6 Play"));
    // Nothing to play, sound or label without an animation: say how to make one.
    const bool any = count() > 0;
    for (auto* w : controls_) w->Enable(any);
    if (hint_ && hint_->IsShown() == any) {
        hint_->Show(!any);
        Layout();
    }
}

bool ScorePanel::setSound(const std::filesystem::path& file) {
    ScoreCanvas* c = current();
    if (!c) return false;
    if (!c->run([&] {
            if (!file.empty()) (void)player::soundDuration(file); // a file that is no sound is refused, nothing changed
            c->document().setAudio(file.empty() ? file : std::filesystem::absolute(file).lexically_normal());
        }))
        return false;
    if (onStatus) onStatus(file.empty() ? std::string("the animation has no sound now") : "sound: " + file.filename().string());
    return true;
}

bool ScorePanel::importLabels(const std::filesystem::path& file) {
    ScoreCanvas* c = current();
    if (!c) return false;
    std::size_t n = 0;
    if (!c->run([&] { n = core::importLabels(c->document(), state_.registry(), file); })) return false;
    // The new rows are the score's first: show them.
    c->view().scrollY = 0;
    c->Refresh();
    if (onStatus) onStatus("imported " + std::to_string(n) + (n == 1 ? " label track" : " label tracks") + " from " + file.filename().string());
    return true;
}

std::pair<ScorePanel::MouthChoice, std::filesystem::path> ScorePanel::askMouthByDialog(const std::string& why) {
    wxMessageDialog d(this,
                      wxString::FromUTF8(why + "\n\nAdd the parameters the mouth shapes drive (mouth.open, mouth.wide, mouth.upper) to the face, "
                                               "then attach the mouth's points to them in the Face Editor (Make master); or choose a map (.ctmap) "
                                               "that says how the shapes drive this face's own parameters."),
                      "The mouth shapes do not fit this face", wxYES_NO | wxCANCEL | wxICON_QUESTION);
    d.SetYesNoCancelLabels("Add the parameters", wxString::FromUTF8("Choose a map\u2026"), "Cancel");
    const int a = d.ShowModal();
    if (a == wxID_YES) return {MouthChoice::AddParameters, {}};
    if (a == wxID_NO) {
        wxFileDialog f(this, "A map of the mouth shapes onto this face", "", "", "Maps (*.ctmap)|*.ctmap", wxFD_OPEN | wxFD_FILE_MUST_EXIST);
        if (f.ShowModal() == wxID_OK) return {MouthChoice::UseMap, f.GetPath().utf8_string()};
    }
    return {MouthChoice::Cancel, {}};
}

std::optional<core::VisemeSet> ScorePanel::mouthShapes(Diagnostics& warnings) {
    if (!state_.hasDocument()) throw Error("lip-sync moves a face's mouth: open the face in the Face Editor first");
    const Profile& profile = state_.document().face().profile;
    if (!visemeMap_.empty() && visemeMapFace_ == state_.document().file() && visemeMapDocument_ == &state_.document()) return core::visemesFromMap(mapping::loadMap(visemeMap_, &warnings), profile, &warnings);
    core::VisemeSet visemes = core::loadVisemes(core::PartLibrary::bundledRepertoire() / "expressions/mouths/visemes");
    if (!core::fittingPrefixes(visemes.shapes.at("A"), profile).empty()) return visemes;
    const std::string why = "The face has none of the parameters the mouth shapes drive (" + core::whyNoFit(visemes.shapes.at("A")) + ").";
    const auto [choice, map] = askMouth ? askMouth(why) : askMouthByDialog(why);
    if (choice == MouthChoice::AddParameters) {
        if (!state_.run([&] { core::addParameters(state_.document(), core::mouthParameters(visemes), "Add the mouth's parameters"); })) return std::nullopt;
        if (onStatus) onStatus("added mouth.open, mouth.wide and mouth.upper: attach the mouth's points to them (Make master) to see it speak");
        return visemes;
    }
    if (choice == MouthChoice::UseMap) {
        core::VisemeSet mapped = core::visemesFromMap(mapping::loadMap(map, &warnings), state_.document().face().profile, &warnings);
        visemeMap_ = map;
        visemeMapFace_ = state_.document().file();
        visemeMapDocument_ = &state_.document();
        return mapped;
    }
    return std::nullopt;
}

bool ScorePanel::lipsyncFromSound(const std::string& transcript, bool quiet) {
    ScoreCanvas* c = current();
    if (!c) return false;
    const std::filesystem::path sound = c->document().audio();
    if (sound.empty()) {
        showError("the animation has no sound to lip-sync: choose it with Sound… first");
        return false;
    }
    Diagnostics warnings;
    std::optional<core::VisemeSet> shapes;
    try {
        shapes = mouthShapes(warnings);
    } catch (const Error& e) {
        showError(e.what());
        return false;
    }
    if (!shapes) return false;
    // Recognition takes seconds (about three times the speech's length without a transcript):
    // it runs beside the window, which keeps drawing, with a progress bar that pulses.
    speech::RecogniserOptions ro;
    ro.transcript = transcript;
    Diagnostics heardWarnings;
    auto job = std::async(std::launch::async, [sound, ro, &heardWarnings] { return speech::lipsyncFromSound(sound, ro, &heardWarnings); });
    {
        std::unique_ptr<wxProgressDialog> progress;
        if (!quiet)
            progress = std::make_unique<wxProgressDialog>("Lip-sync from the sound", wxString::FromUTF8("Listening to " + sound.filename().string() + "\u2026"), 100,
                                                          this, wxPD_APP_MODAL | wxPD_AUTO_HIDE | wxPD_ELAPSED_TIME);
        while (job.wait_for(std::chrono::milliseconds(100)) != std::future_status::ready)
            if (progress) progress->Pulse();
    }
    speech::SoundLipsync heard;
    try {
        heard = job.get();
    } catch (const Error& e) {
        showError(e.what());
        return false;
    }
    for (const auto& w : heardWarnings.warnings()) warnings.warn(w);
    if (heard.mouth.labels.empty()) {
        showError(sound.filename().string() + ": no speech heard in it");
        return false;
    }
    std::vector<std::string> changed;
    std::size_t mouthTrack = 0;
    const std::string key = "lip-sync from the sound";
    if (!c->run([&] {
            // The recognised tracks beside the user's own, under names of their own if taken.
            auto tracks = c->document().labels();
            for (LabelTrack* t : {&heard.phonemes, &heard.mouth}) {
                const std::string base = t->name;
                for (int n = 2; std::any_of(tracks.begin(), tracks.end(), [&](const LabelTrack& x) { return x.name == t->name; }); ++n)
                    t->name = base + " " + std::to_string(n);
                tracks.push_back(*t);
            }
            mouthTrack = tracks.size() - 1;
            c->document().breakMerge();
            c->document().replaceLabels(std::move(tracks), "Lip-sync from the sound", key);
            try {
                changed = core::lipsyncTrack(c->document(), state_.document().face().profile, *shapes, mouthTrack, {}, &warnings, key);
            } catch (...) {
                c->document().withdraw(); // the tracks go with the motion that failed, for good
                throw;
            }
        }))
        return false;
    c->view().scrollY = 0;
    c->Refresh();
    if (onStatus)
        onStatus("the mouth speaks " + sound.filename().string() + " on " + std::to_string(changed.size()) + " channels (" +
                 std::to_string(heard.mouth.labels.size()) + " mouth shapes" + (transcript.empty() ? ", recognised freely" : ", aligned to the words") + ")" +
                 (warnings.warnings().empty() ? std::string() : ": " + std::string(warnings.warnings().front().what())));
    return true;
}

bool ScorePanel::lipsync(std::optional<std::size_t> track) {
    ScoreCanvas* c = current();
    if (!c) return false;
    // The selected label's track, else the one named "mouth" (a lip-sync file's shapes), else
    // the first.
    const auto& tracks = c->document().labels();
    std::size_t t = 0;
    if (track) t = *track;
    else
        for (std::size_t i = 0; i < tracks.size(); ++i)
            if (tracks[i].name == "mouth") t = i;
    std::vector<std::string> changed;
    Diagnostics warnings;
    std::optional<core::VisemeSet> visemes;
    try {
        visemes = mouthShapes(warnings);
    } catch (const Error& e) {
        showError(e.what());
        return false;
    }
    if (!visemes) return false;
    if (!c->run([&] { changed = core::lipsyncTrack(c->document(), state_.document().face().profile, *visemes, t, {}, &warnings); })) return false;
    c->Refresh();
    if (onStatus)
        onStatus("the mouth speaks the track '" + tracks[t].name + "' on " + std::to_string(changed.size()) + " channels" +
                 (warnings.warnings().empty() ? std::string() : " (" + std::string(warnings.warnings().front().what()) + ")"));
    return true;
}

bool ScorePanel::exportLabels(std::size_t track, const std::filesystem::path& file) {
    ScoreCanvas* c = current();
    if (!c || track >= c->document().labels().size()) return false;
    try {
        core::exportAudacityLabels(c->document().labels()[track], file);
        if (onStatus) onStatus("wrote the label track '" + c->document().labels()[track].name + "' to " + file.string());
        return true;
    } catch (const Error& e) {
        showError(e.what());
        return false;
    }
}

bool ScorePanel::exportMovieScript(const std::filesystem::path& file, double fps) {
    ScoreCanvas* c = current();
    if (!c || !state_.hasDocument()) return false;
    try {
        saveMovieScript(sampleAnimation(c->document().animation(), &state_.document().face().profile, fps, 0, lengthOf(c, false)), file);
        if (onStatus) onStatus("wrote the movie script " + file.string());
        return true;
    } catch (const Error& e) {
        showError(e.what());
        return false;
    }
}

bool ScorePanel::exportVideo(const std::filesystem::path& file, double fps, bool quiet) {
    ScoreCanvas* c = current();
    if (!c || !state_.hasDocument()) return false;
    const Face& face = state_.document().face();
    player::AnimationSource source(c->document().animation());
    player::ExportOptions o;
    o.width = std::max(2, static_cast<int>(std::lround(face.width)) / 2 * 2);
    o.height = std::max(2, static_cast<int>(std::lround(face.height)) / 2 * 2);
    o.fps = fps;
    o.to = lengthOf(c, false);
    o.background = face.background;
    std::unique_ptr<wxProgressDialog> progress;
    if (!quiet)
        progress = std::make_unique<wxProgressDialog>("Export", wxString::FromUTF8("Writing " + file.filename().string()), 100, this,
                                                      wxPD_APP_MODAL | wxPD_CAN_ABORT | wxPD_AUTO_HIDE | wxPD_ELAPSED_TIME | wxPD_REMAINING_TIME);
    try {
        const ExporterType& type = player::chooseExporter(state_.registry(), file, false);
        if (type.takesAudio && !c->document().audio().empty()) o.audio = c->document().audio();
        const player::ExportSummary done = player::exportToFile(state_.registry(), face, source, o, file, [&](std::size_t n, std::size_t total) {
            if (progress && !progress->Update(static_cast<int>(n * 100 / std::max<std::size_t>(1, total)))) throw Error("the export was cancelled");
        }, &type);
        // As the command line does: a face without a background in a format without
        // transparency is drawn over black, and the user should hear it before opening the file.
        const bool overBlack = done.written.find("drawn over black") != std::string::npos;
        if (overBlack && !quiet)
            wxMessageBox(wxString::FromUTF8("The face has no background and " + file.filename().string() +
                                            " cannot be transparent: it is drawn over black. Give the face a background (Properties, with "
                                            "nothing selected) or export to a format with transparency (WebM, GIF, PNG frames)."),
                         "Export", wxOK | wxICON_WARNING, this);
        if (onStatus)
            onStatus("wrote the video " + file.string() + (o.audio.empty() ? "" : ", with the sound") + (overBlack ? "; drawn over black: the face has no background" : ""));
        return true;
    } catch (const Error& e) {
        showError(e.what());
        return false;
    }
}

} // namespace chartoon::studio
