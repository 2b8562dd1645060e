// Errors that carry where they happened: a file, a line, and what was being done.
#pragma once

#include <chartoon/export.hpp>

#include <stdexcept>
#include <string>
#include <vector>

namespace chartoon {

// One problem in a file or a call. what() reads "file:line: message" (file and line are
// left out when unknown), followed by " (context)" when there is one.
class CHARTOON_API Error : public std::runtime_error {
public:
    explicit Error(std::string message, std::string file = {}, int line = 0,
                   std::string context = {});

    const std::string& message() const noexcept { return message_; }
    const std::string& file() const noexcept { return file_; }
    int line() const noexcept { return line_; }
    const std::string& context() const noexcept { return context_; }

private:
    std::string message_, file_, context_;
    int line_;
};

// Several problems found in one pass (a file with many mistakes is reported whole).
// what() holds one line per problem.
class CHARTOON_API ErrorList : public Error {
public:
    explicit ErrorList(std::vector<Error> errors);
    const std::vector<Error>& errors() const noexcept { return errors_; }

private:
    std::vector<Error> errors_;
};

// Collects problems while reading, so that one run reports every problem it can find.
class CHARTOON_API Diagnostics {
public:
    void add(Error e) { errors_.push_back(std::move(e)); }
    void add(const std::string& file, int line, const std::string& message) {
        errors_.emplace_back(message, file, line);
    }
    // Something that does not stop the file from being read but is probably a mistake.
    void warn(Error e) { warnings_.push_back(std::move(e)); }
    bool empty() const noexcept { return errors_.empty(); }
    const std::vector<Error>& errors() const noexcept { return errors_; }
    const std::vector<Error>& warnings() const noexcept { return warnings_; }
    // Throws the collected problems (an Error for one, an ErrorList for several).
    void throwIfAny() const;
    // Runs f; a chartoon::Error it throws is collected instead, so reading goes on with
    // the next item. Returns whether f succeeded.
    template <class F>
    bool collect(F&& f) {
        try {
            f();
            return true;
        } catch (const ErrorList& list) {
            for (const auto& e : list.errors()) add(e);
        } catch (const Error& e) {
            add(e);
        }
        return false;
    }

private:
    std::vector<Error> errors_, warnings_;
};

} // namespace chartoon
