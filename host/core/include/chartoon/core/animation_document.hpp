// An open animation with its undo history: every operator runs as one undoable step.
#pragma once

#include <chartoon/animation.hpp>
#include <chartoon/operator.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace chartoon::core {

class AnimationDocument {
public:
    explicit AnimationDocument(Animation a, std::filesystem::path file = {});
    static AnimationDocument open(const std::filesystem::path& file);

    const Animation& animation() const { return animation_; }
    const std::filesystem::path& file() const { return file_; }

    // Runs the operator on the animation as one step ("Smooth 1–2 s"); on failure nothing
    // changes and chartoon::Error says why.
    void apply(const OperatorType& op, const OperatorCall& call);
    // Any other change, as one step.
    void replace(Animation a, std::string description);

    bool canUndo() const { return !undo_.empty(); }
    bool canRedo() const { return !redo_.empty(); }
    std::string undoDescription() const { return undo_.empty() ? std::string() : undo_.back().description; }
    bool undo();
    bool redo();
    bool modified() const { return serial_ != savedSerial_; }
    void save();
    void saveAs(const std::filesystem::path& file);

private:
    struct Step {
        std::string description;
        Animation before, after;
        std::uint64_t serial;
    };
    Animation animation_;
    std::filesystem::path file_;
    std::vector<Step> undo_, redo_;
    std::uint64_t serial_ = 0, nextSerial_ = 1, savedSerial_ = 0;
};

} // namespace chartoon::core
