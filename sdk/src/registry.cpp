#include <chartoon/error.hpp>
#include <chartoon/registry.hpp>

namespace chartoon {

Registry::Registry() = default;
Registry::~Registry() = default;
Registry::Registry(Registry&&) noexcept = default;
Registry& Registry::operator=(Registry&&) noexcept = default;

void Registry::addComponentType(ComponentType type) {
    if (type.id.empty()) throw Error("a component type needs an id");
    if (!type.create) throw Error("component type '" + type.id + "' has no factory");
    if (type.version < 1) throw Error("component type '" + type.id + "' needs a version of 1 or more");
    if (componentTypes_.count(type.id)) throw Error("component type '" + type.id + "' is already registered");
    if (type.displayName.empty()) type.displayName = type.id;
    std::string id = type.id;
    componentTypes_.emplace(std::move(id), std::make_shared<ComponentType>(std::move(type)));
}

const ComponentType* Registry::componentType(std::string_view id) const {
    auto it = componentTypes_.find(id);
    return it == componentTypes_.end() ? nullptr : it->second.get();
}

std::vector<const ComponentType*> Registry::componentTypes() const {
    std::vector<const ComponentType*> out;
    for (const auto& [id, t] : componentTypes_) out.push_back(t.get());
    return out;
}

void Registry::merge(Registry&& staged, const std::string& pluginId,
                     const std::shared_ptr<const void>& library) {
    for (const auto& [id, t] : staged.componentTypes_) {
        if (auto mine = componentTypes_.find(id); mine != componentTypes_.end()) {
            std::string owner = mine->second->pluginId.empty() ? "the host" : "plugin '" + mine->second->pluginId + "'";
            throw Error("component type '" + id + "' is already registered by " + owner);
        }
    }
    for (auto& [id, t] : staged.componentTypes_) {
        t->pluginId = pluginId;
        t->library = library;
        componentTypes_.emplace(id, std::move(t));
    }
    staged.componentTypes_.clear();
}

} // namespace chartoon
