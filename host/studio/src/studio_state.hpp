// What every window of the studio shares: the open document, the selection, the Test Mode
// values, the registry and the library, and one signal saying that something changed.
#pragma once

#include <chartoon/core/change_set.hpp>
#include <chartoon/core/commands.hpp>
#include <chartoon/core/document.hpp>
#include <chartoon/core/part_library.hpp>
#include <chartoon/core/selection.hpp>
#include <chartoon/parameter.hpp>
#include <chartoon/pose.hpp>
#include <chartoon/registry.hpp>

#include <array>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <vector>

namespace chartoon::studio {

enum class Change { Document = 1, Selection = 2, Values = 4, View = 8, All = 15 };
inline int operator|(Change a, Change b) { return static_cast<int>(a) | static_cast<int>(b); }

// A point of a component, as the canvas and the properties panel point at it.
struct PointRef {
    std::string component;
    std::size_t index = 0;
    bool operator==(const PointRef&) const = default;
};

class StudioState {
public:
    explicit StudioState(Registry& registry);

    Registry& registry() { return registry_; }
    core::PartLibrary& library() { return library_; }
    core::Document& document() { return *document_; }
    bool hasDocument() const { return document_ != nullptr; }
    void setDocument(core::Document doc);

    core::Selection& selection() { return selection_; }
    std::optional<PointRef>& selectedPoint() { return point_; }
    // Test Mode values by parameter id (a parameter without one is at its neutral).
    std::map<std::string, double> testValues;
    ParameterValues values() const;
    void setValues(const ParameterValues& v);
    bool testMode = false;
    // Entering or leaving Test Mode; leaving puts every parameter back at its neutral, so
    // the sliders and the canvas agree.
    void setTestMode(bool on);
    // Every parameter back at its neutral (the sliders too).
    void resetValues();
    // Layers hidden or locked in the editor only (not saved): by Layer::order().
    std::array<bool, 20> hiddenLayers{}, lockedLayers{};

    // The face posed with the Test Mode values (or at neutral outside Test Mode), cached.
    const Pose& pose();

    // Runs an editing command; an Error is shown through the error handler and changes
    // nothing. Returns whether it succeeded.
    bool run(const std::function<void()>& command);
    // The same, a problem given back in `problem` instead of reported (a panel that says it
    // beside its own field).
    bool run(const std::function<void()>& command, std::string& problem);

    // What the document changes being signalled (Change::Document) did, gathered from the
    // document's change sets since the last signal; nullptr when anything may have changed
    // (another document was opened). Views update from it instead of rebuilding.
    const core::ChangeSet* documentChanges() const { return everything_ ? nullptr : &signalled_; }

    using Listener = std::function<void(int changes)>;
    void listen(Listener l) { listeners_.push_back(std::move(l)); }
    void changed(int changes);
    void changed(Change c) { changed(static_cast<int>(c)); }
    std::function<void(const std::string&)> onError;
    // Asks the user a question (wxMessageBox's style flags: wxYES_NO, wxCANCEL, …) and
    // returns wxYES, wxNO or wxCANCEL; tests answer it themselves.
    std::function<int(const std::string& message, const std::string& title, long style)> ask;
    // Asks which parameter a new master moves by (nullopt: cancelled); a dialog unless
    // replaced (tests answer it).
    std::function<std::optional<core::MasterSetup>(const std::string& component, std::size_t point, char axis)> askMaster;

private:
    Registry& registry_;
    core::PartLibrary library_;
    std::unique_ptr<core::Document> document_;
    core::Selection selection_;
    std::optional<PointRef> point_;
    std::optional<Pose> pose_;
    std::vector<Listener> listeners_;
    core::ChangeSet pending_, signalled_; // gathered from the document; being signalled
    bool everything_ = true;
};

} // namespace chartoon::studio
