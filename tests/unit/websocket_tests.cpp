// The WebSocket server of the web player's live mode as a hostile client meets it: handshakes
// of another origin or path or with a malformed key are refused with an HTTP answer, data a
// viewer should not send closes it, clients beyond the cap are turned away politely, and
// running out of descriptors does not stop it accepting (docs/web.md, "Live mode").
#include "../../host/websocket/src/handshake.hpp"
#include "test_support.hpp"

#include <chartoon/websocket/broadcaster.hpp>

#include <catch2/catch.hpp>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <thread>

using namespace chartoon;
using namespace chartoon::websocket;
using namespace std::chrono_literals;

namespace {

constexpr const char* goodKey = "dGhlIHNhbXBsZSBub25jZQ==";

using test::eventually;

// A client speaking raw bytes, so that it can say what no well-behaved client says.
class Client {
public:
    explicit Client(unsigned short port) {
        fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
        sockaddr_in a{};
        a.sin_family = AF_INET;
        a.sin_port = htons(port);
        ::inet_pton(AF_INET, "127.0.0.1", &a.sin_addr);
        connected_ = ::connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
    }
    ~Client() { ::close(fd_); }
    Client(const Client&) = delete;
    bool connected() const { return connected_; }
    void send(const std::string& s) { (void)::send(fd_, s.data(), s.size(), MSG_NOSIGNAL); }
    // Everything that arrives within `wait` of the last byte, or until the server closes.
    std::string receive(std::chrono::milliseconds wait = 1000ms) {
        std::string got;
        char buf[4096];
        pollfd p{fd_, POLLIN, 0};
        while (::poll(&p, 1, static_cast<int>(wait.count())) > 0) {
            const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
            if (n <= 0) {
                closed_ = true;
                break;
            }
            got.append(buf, static_cast<std::size_t>(n));
            if (got.find("\r\n\r\n") != std::string::npos && stopAtHeaders_) break;
        }
        return got;
    }
    std::string handshake(const std::string& path = "/", const std::string& key = goodKey, const std::string& origin = {}) {
        send("GET " + path + " HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\nConnection: Upgrade\r\nSec-WebSocket-Key: " + key +
             "\r\nSec-WebSocket-Version: 13\r\n" + (origin.empty() ? std::string() : "Origin: " + origin + "\r\n") + "\r\n");
        stopAtHeaders_ = true;
        std::string r = receive();
        stopAtHeaders_ = false;
        return r;
    }
    bool closed() const { return closed_; }

private:
    int fd_ = -1;
    bool connected_ = false, closed_ = false, stopAtHeaders_ = false;
};

std::string statusLine(const std::string& response) { return response.substr(0, response.find("\r\n")); }

// A client's data frame: masked, as the protocol requires of clients.
std::string maskedFrame(const std::string& payload, std::uint64_t claimedLength = 0) {
    const std::uint64_t n = claimedLength ? claimedLength : payload.size();
    std::string f;
    f += static_cast<char>(0x81); // FIN, text
    if (n < 126) f += static_cast<char>(0x80 | n);
    else if (n < 65536) {
        f += static_cast<char>(0x80 | 126);
        f += static_cast<char>(n >> 8);
        f += static_cast<char>(n & 255);
    } else {
        f += static_cast<char>(0x80 | 127);
        for (int i = 7; i >= 0; --i) f += static_cast<char>((n >> (8 * i)) & 255);
    }
    const char mask[4] = {1, 2, 3, 4};
    f.append(mask, 4);
    for (std::size_t i = 0; i < payload.size(); ++i) f += static_cast<char>(payload[i] ^ mask[i % 4]);
    return f;
}

} // namespace

TEST_CASE("WebSocket handshakes: keys, paths and origins as the server judges them") {
    CHECK(wellFormedKey(goodKey));
    CHECK_FALSE(wellFormedKey("short"));
    CHECK_FALSE(wellFormedKey("dGhlIHNhbXBsZSBub25jZQ"));   // no padding
    CHECK_FALSE(wellFormedKey("dGhlIHNhbXBsZSBub25jZR=="));  // padding bits set: not 16 bytes as written
    CHECK_FALSE(wellFormedKey("dGhlIHNhbXBsZSBub2*jZQ=="));  // not base64
    BroadcastOptions o;
    CHECK(trustedOrigin("http://localhost:8000", o, "127.0.0.1"));
    CHECK(trustedOrigin("http://127.0.0.1", o, "127.0.0.1"));
    CHECK(trustedOrigin("https://[::1]:8443", o, "127.0.0.1"));
    CHECK(trustedOrigin("HTTP://LOCALHOST:8000", o, "127.0.0.1"));
    CHECK_FALSE(trustedOrigin("https://evil.example", o, "127.0.0.1"));
    CHECK_FALSE(trustedOrigin("http://localhost.evil.example", o, "127.0.0.1"));
    CHECK_FALSE(trustedOrigin("http://127.0.0.1.evil.example", o, "127.0.0.1"));
    CHECK_FALSE(trustedOrigin("http://localhost:8000/path", o, "127.0.0.1"));
    CHECK_FALSE(trustedOrigin("null", o, "127.0.0.1"));
    // The address listened on serves its own pages; "any address" trusts no site for it.
    CHECK(trustedOrigin("http://192.168.1.5:8000", o, "192.168.1.5"));
    CHECK_FALSE(trustedOrigin("http://192.168.1.5:8000", o, "0.0.0.0"));
    o.origins = {"https://studio.example:8443", "null"};
    CHECK(trustedOrigin("https://studio.example:8443", o, "127.0.0.1"));
    CHECK(trustedOrigin("null", o, "127.0.0.1"));
    CHECK_FALSE(trustedOrigin("https://studio.example", o, "127.0.0.1"));
    // Ports as numbers, a scheme's own port the same as none, case aside.
    o.origins = {"https://b.example:443", "https://c.example:08443", "HTTP://D.EXAMPLE"};
    CHECK(trustedOrigin("https://b.example", o, "127.0.0.1"));
    CHECK(trustedOrigin("https://c.example:8443", o, "127.0.0.1"));
    CHECK(trustedOrigin("http://d.example:80", o, "127.0.0.1"));
    CHECK_FALSE(trustedOrigin("http://b.example", o, "127.0.0.1"));
    CHECK(canonicalOrigin("https://b.example") == "https://b.example:443");
    CHECK_FALSE(canonicalOrigin("https://b.example/"));
    o.origins = {"*"};
    CHECK(trustedOrigin("https://anything.example", o, "127.0.0.1"));

    BroadcastOptions none;
    HandshakeRequest r{"GET", "/", "websocket", goodKey, "13", std::nullopt};
    CHECK_FALSE(checkHandshake(r, none, "127.0.0.1"));
    r.target = "/?face=1";
    CHECK_FALSE(checkHandshake(r, none, "127.0.0.1"));
    r.target = "/etc/passwd";
    CHECK(checkHandshake(r, none, "127.0.0.1")->status == 404);
    r.target = "/";
    r.method = "POST";
    CHECK(checkHandshake(r, none, "127.0.0.1")->status == 405);
    r.method = "GET";
    r.upgrade = "";
    CHECK(checkHandshake(r, none, "127.0.0.1")->status == 426);
    r.upgrade = "WebSocket";
    r.key = "short";
    CHECK(checkHandshake(r, none, "127.0.0.1")->status == 400);
    r.key = goodKey;
    r.origin = "https://evil.example";
    const auto refused = checkHandshake(r, none, "127.0.0.1");
    REQUIRE(refused);
    CHECK(refused->status == 403);
    CHECK_THAT(refused->reason, Catch::Contains("a page from https://evil.example may not read this stream"));
}

TEST_CASE("the WebSocket server answers what it refuses in HTTP and takes what it should") {
    Broadcaster b("127.0.0.1", 0);
    {
        Client c(b.port());
        CHECK(statusLine(c.handshake("/", goodKey, "https://evil.example")) == "HTTP/1.1 403 Forbidden");
    }
    {
        Client c(b.port());
        CHECK(statusLine(c.handshake("/", "short")) == "HTTP/1.1 400 Bad Request");
    }
    {
        Client c(b.port());
        CHECK(statusLine(c.handshake("/../etc/passwd")) == "HTTP/1.1 404 Not Found");
    }
    {
        Client c(b.port());
        const auto r = c.handshake("/", goodKey, "http://127.0.0.1:8000");
        CHECK(statusLine(r) == "HTTP/1.1 101 Switching Protocols");
        // RFC 6455's own example: this key's accept value.
        CHECK_THAT(r, Catch::Contains("s3pPLMBiTxaQ9kYGzzhZRbK+xOo="));
        REQUIRE(eventually([&] { return b.stats().clients == 1; }));
    }
    CHECK(b.stats().refused == 3);
    const auto why = b.refusals();
    REQUIRE(why.size() == 3);
    CHECK_THAT(why[0], Catch::Contains("(403): a page from https://evil.example may not read this stream"));
}

TEST_CASE("a WebSocket client that sends data, or one message too large, is closed and its bytes are not held") {
    Broadcaster b("127.0.0.1", 0);
    {
        Client c(b.port());
        REQUIRE(statusLine(c.handshake()) == "HTTP/1.1 101 Switching Protocols");
        c.send(maskedFrame("hello"));
        const auto got = c.receive();
        // A close frame (opcode 8) with code 1008, "policy violation".
        REQUIRE(got.size() >= 4);
        CHECK(static_cast<unsigned char>(got[0]) == 0x88);
        CHECK(((static_cast<unsigned char>(got[2]) << 8) | static_cast<unsigned char>(got[3])) == 1008);
        CHECK(eventually([&] { return b.stats().closed == 1; }));
    }
    // 40 clients each announcing a 16 MiB message and sending the first MiB of it: the server
    // reads no more than the header before closing each (it held 16 MiB a client before).
    const std::size_t before = test::residentBytes();
    std::vector<std::unique_ptr<Client>> clients;
    const std::string mib(1 << 20, 'x');
    for (int i = 0; i < 40; ++i) {
        clients.push_back(std::make_unique<Client>(b.port()));
        REQUIRE(statusLine(clients.back()->handshake()) == "HTTP/1.1 101 Switching Protocols");
        clients.back()->send(maskedFrame(mib.substr(0, 1000), 16u << 20));
        clients.back()->send(mib);
    }
    for (auto& c : clients) {
        const auto got = c->receive();
        CHECK((got.size() >= 4 && static_cast<unsigned char>(got[0]) == 0x88 &&
               ((static_cast<unsigned char>(got[2]) << 8) | static_cast<unsigned char>(got[3])) == 1009));
    }
    const std::size_t after = test::residentBytes();
    INFO("resident memory before " << before / 1024 << " KiB, after " << after / 1024 << " KiB");
    CHECK(after < before + (32u << 20));
    CHECK(eventually([&] { return b.stats().clients == 0; }));
}

TEST_CASE("clients beyond the WebSocket server's cap are refused with 503 until one leaves") {
    BroadcastOptions o;
    o.maxClients = 4;
    Broadcaster b("127.0.0.1", 0, o);
    std::vector<std::unique_ptr<Client>> clients;
    for (int i = 0; i < 4; ++i) {
        clients.push_back(std::make_unique<Client>(b.port()));
        REQUIRE(statusLine(clients.back()->handshake()) == "HTTP/1.1 101 Switching Protocols");
    }
    REQUIRE(eventually([&] { return b.stats().clients == 4; }));
    {
        Client fifth(b.port());
        const auto r = fifth.handshake();
        CHECK(statusLine(r) == "HTTP/1.1 503 Service Unavailable");
        CHECK_THAT(r, Catch::Contains("Retry-After: 2"));
    }
    clients.pop_back();
    REQUIRE(eventually([&] { return b.stats().clients == 3; }));
    Client again(b.port());
    CHECK(statusLine(again.handshake()) == "HTTP/1.1 101 Switching Protocols");
}

TEST_CASE("out of file descriptors, the WebSocket server waits and then accepts again") {
    Broadcaster b("127.0.0.1", 0);
    std::vector<int> waiting;
    for (int i = 0; i < 3; ++i) waiting.push_back(::socket(AF_INET, SOCK_STREAM, 0));
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(b.port());
    ::inet_pton(AF_INET, "127.0.0.1", &a.sin_addr);
    const double spent = test::cpuSecondsWithoutDescriptors([&] {
        for (int c : waiting) CHECK(::connect(c, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0);
    });
    INFO("CPU time over 1 s without descriptors: " << spent << " s");
    CHECK(spent < 0.2);
    for (int c : waiting) ::close(c);
    // It accepted nothing for good before: a new page now gets in.
    Client later(b.port());
    CHECK(statusLine(later.handshake()) == "HTTP/1.1 101 Switching Protocols");
    bool said = false;
    for (const auto& m : b.refusals()) said = said || m.find("a connection could not be accepted (Too many open files)") != std::string::npos;
    CHECK(said);
}
