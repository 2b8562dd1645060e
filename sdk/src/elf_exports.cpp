#include "elf_exports.hpp"

#include <elf.h>

#include <cstring>
#include <fstream>
#include <vector>

namespace chartoon::elf {

namespace {

// The machine this SDK was built for, as ELF headers name it.
constexpr Elf64_Half hostMachine =
#if defined(__x86_64__)
    EM_X86_64;
#elif defined(__aarch64__)
    EM_AARCH64;
#elif defined(__riscv)
    EM_RISCV;
#else
    EM_NONE; // not checked
#endif

class File {
public:
    explicit File(const std::filesystem::path& p) : in_(p, std::ios::binary) {
        in_.seekg(0, std::ios::end);
        size_ = in_ ? static_cast<std::uint64_t>(in_.tellg()) : 0;
    }
    bool read(std::uint64_t at, std::uint64_t n, void* into) {
        if (!in_ || at > size_ || n > size_ - at) return false;
        in_.seekg(static_cast<std::streamoff>(at));
        return static_cast<bool>(in_.read(static_cast<char*>(into), static_cast<std::streamsize>(n)));
    }
    std::uint64_t size() const { return size_; }

private:
    std::ifstream in_;
    std::uint64_t size_ = 0;
};

} // namespace

Inspection inspect(const std::filesystem::path& path, const std::string& name) {
    Inspection r;
    File f(path);
    Elf64_Ehdr h{};
    if (!f.read(0, EI_NIDENT, &h)) return r.problem = "cannot be read", r;
    if (std::memcmp(h.e_ident, ELFMAG, SELFMAG) != 0) return r.problem = "not a shared library (it does not start with an ELF header)", r;
    if (h.e_ident[EI_CLASS] != ELFCLASS64) return r.problem = "a 32-bit library; this program is 64-bit", r;
    if (h.e_ident[EI_DATA] != ELFDATA2LSB) return r.problem = "a big-endian library; this machine is little-endian", r;
    if (!f.read(0, sizeof h, &h)) return r.problem = "its ELF header is cut short", r;
    if (h.e_type != ET_DYN) return r.problem = "not a shared library (an ELF file of another kind: build it with add_library(… MODULE …))", r;
    if (hostMachine != EM_NONE && h.e_machine != hostMachine) return r.problem = "built for another processor (ELF machine " + std::to_string(h.e_machine) + ")", r;
    if (h.e_shoff == 0 || h.e_shnum == 0 || h.e_shentsize != sizeof(Elf64_Shdr)) return r; // no sections: loading tells
    if (h.e_shnum > 65535) return r;
    std::vector<Elf64_Shdr> sections(h.e_shnum);
    if (!f.read(h.e_shoff, sections.size() * sizeof(Elf64_Shdr), sections.data())) return r.problem = "its section table lies beyond its end", r;
    for (const auto& s : sections) {
        if (s.sh_type != SHT_DYNSYM) continue;
        if (s.sh_entsize != sizeof(Elf64_Sym) || s.sh_link >= sections.size()) return r;
        const auto& strings = sections[s.sh_link];
        // Bounded by the file itself: what a section claims beyond it is not read.
        if (s.sh_size > f.size() || strings.sh_size > f.size()) return r.problem = "its dynamic symbols lie beyond its end", r;
        std::vector<char> text(strings.sh_size);
        std::vector<Elf64_Sym> symbols(s.sh_size / sizeof(Elf64_Sym));
        if (!f.read(strings.sh_offset, text.size(), text.data()) || !f.read(s.sh_offset, symbols.size() * sizeof(Elf64_Sym), symbols.data()))
            return r.problem = "its dynamic symbols lie beyond its end", r;
        for (const auto& sym : symbols) {
            if (sym.st_name >= text.size() || sym.st_shndx == SHN_UNDEF) continue;
            const auto binding = ELF64_ST_BIND(sym.st_info);
            if (binding != STB_GLOBAL && binding != STB_WEAK) continue;
            const char* at = text.data() + sym.st_name;
            const std::size_t room = text.size() - sym.st_name;
            if (strnlen(at, room) == name.size() && std::memcmp(at, name.data(), name.size()) == 0) {
                r.symbol = Exports::Yes;
                return r;
            }
        }
        r.symbol = Exports::No;
        return r;
    }
    r.symbol = Exports::No; // sections but no dynamic symbols: it exports nothing
    return r;
}

} // namespace chartoon::elf
