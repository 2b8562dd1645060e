// Boost.Beast, kept in this one file: it is slow to compile and nothing else needs to see it.
// One io_context on one thread; each session writes one message at a time (Beast allows one
// outstanding write per stream) from its own queue, and reads only to notice a close.
#include <utility> // before Asio: Boost 1.74's awaitable.hpp uses std::exchange without it (g++ 12, C++20)

#include "handshake.hpp"

#include <chartoon/error.hpp>
#include <chartoon/websocket/broadcaster.hpp>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include <atomic>
#include <chrono>
#include <algorithm>
#include <deque>
#include <optional>
#include <mutex>
#include <set>
#include <thread>

namespace chartoon::websocket {

namespace beast = boost::beast;
namespace ws = beast::websocket;
namespace http = beast::http;
namespace net = boost::asio;
using tcp = net::ip::tcp;

namespace {
// A page that has not read this many messages is behind by seconds: what it has not been sent
// yet is dropped, oldest first, rather than held for it.
constexpr std::size_t maxQueued = 64;
// A request to open a WebSocket is a few hundred bytes of headers.
constexpr std::uint32_t maxRequestHeader = 8192;
// Seconds a client has to finish its request before it is closed.
constexpr int handshakeSeconds = 5;
constexpr std::size_t keptRefusals = 8;
} // namespace

class Broadcaster::Impl : public std::enable_shared_from_this<Broadcaster::Impl> {
public:
    class Session;

    // Declared before the io_context: sessions leave this set as the context destroys them.
    std::set<Session*> sessions;
    std::atomic<std::size_t> accepted{0}, sent{0}, dropped{0}, connected{0}, refused{0}, closedForSending{0};
    std::size_t alive = 0;   // sessions in existence (shaking hands or joined), on the io thread
    std::size_t joining = 0; // judged and let in, their WebSocket not yet accepted
    BroadcastOptions options;
    std::string listenHost;
    mutable std::mutex refusalsMutex;
    std::deque<std::string> refusalReasons;
    std::chrono::milliseconds acceptRest{0};
    std::mutex greetingMutex;
    std::shared_ptr<const std::string> greeting;

    net::io_context ioc{1};
    net::executor_work_guard<net::io_context::executor_type> work = net::make_work_guard(ioc);
    tcp::acceptor acceptor{ioc};
    net::steady_timer acceptTimer{ioc};
    std::thread thread;
    unsigned short port = 0;

    void accept();
    void refuse(const std::string& why) {
        ++refused;
        std::lock_guard lock(refusalsMutex);
        if (refusalReasons.size() == keptRefusals) refusalReasons.pop_front();
        refusalReasons.push_back(why);
    }
    void broadcast(std::shared_ptr<const std::string> text);
    void closeAll();
};

class Broadcaster::Impl::Session : public std::enable_shared_from_this<Session> {
public:
    Session(tcp::socket s, Impl& hub) : ws_(std::move(s)), hub_(hub) {
        ++hub_.alive;
        try {
            peer_ = ws_.next_layer().socket().remote_endpoint().address().to_string();
        } catch (...) {
        }
    }
    ~Session() {
        leave();
        --hub_.alive;
    }

    // The request is read first and judged (path, key, Origin, room) before the WebSocket is
    // accepted: what is refused gets an HTTP answer saying why, and is closed.
    void start() {
        ws_.next_layer().expires_after(std::chrono::seconds(handshakeSeconds));
        parser_.emplace();
        parser_->header_limit(maxRequestHeader);
        parser_->body_limit(0);
        http::async_read(ws_.next_layer(), requestBuffer_, *parser_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
            if (ec) {
                if (ec != net::error::operation_aborted && ec != http::error::end_of_stream && ec != net::error::eof)
                    self->hub_.refuse("a request from " + self->peer_ + " that is not one: " + ec.message());
                return;
            }
            self->judge();
        });
    }

    void send(std::shared_ptr<const std::string> text) {
        if (closing_) return;
        queue_.push_back(std::move(text));
        // The front is being written; the next oldest goes.
        if (queue_.size() > maxQueued) {
            queue_.erase(queue_.begin() + 1);
            ++hub_.dropped;
        }
        if (queue_.size() == 1) write();
    }

    void close(ws::close_reason reason = ws::close_code::going_away) {
        if (closing_) return;
        closing_ = true;
        // The front may be being written: its bytes stay until the write is done.
        if (queue_.size() > 1) queue_.erase(queue_.begin() + 1, queue_.end());
        ws_.async_close(reason, [self = shared_from_this()](beast::error_code) { self->leave(); });
    }

private:
    void judge() {
        const auto& req = parser_->get();
        HandshakeRequest r;
        r.method = std::string_view(req.method_string().data(), req.method_string().size());
        r.target = std::string_view(req.target().data(), req.target().size());
        auto field = [&](http::field f) {
            const auto it = req.find(f);
            return it == req.end() ? std::optional<std::string_view>{} : std::string_view(it->value().data(), it->value().size());
        };
        r.upgrade = field(http::field::upgrade).value_or("");
        r.key = field(http::field::sec_websocket_key).value_or("");
        r.version = field(http::field::sec_websocket_version).value_or("");
        r.origin = field(http::field::origin);
        auto refusal = checkHandshake(r, hub_.options, hub_.listenHost);
        if (!refusal && hub_.connected + hub_.joining >= hub_.options.maxClients)
            refusal = Refusal{503, "the player serves " + std::to_string(hub_.options.maxClients) + " pages at once; try again when one leaves"};
        if (refusal) return answer(*refusal);
        ws_.next_layer().expires_never();
        ws_.set_option(ws::stream_base::timeout::suggested(beast::role_type::server));
        ws_.read_message_max(hub_.options.maxMessage);
        // Counted toward the cap from here: a burst judged before any accept completes
        // would all pass otherwise.
        ++hub_.joining;
        ws_.async_accept(req, [self = shared_from_this()](beast::error_code ec) {
            --self->hub_.joining;
            if (ec) return self->hub_.refuse("the handshake with " + self->peer_ + " failed: " + ec.message());
            self->ws_.text(true);
            self->hub_.sessions.insert(self.get());
            ++self->hub_.connected;
            self->joined_ = true;
            std::shared_ptr<const std::string> hello;
            {
                std::lock_guard lock(self->hub_.greetingMutex);
                hello = self->hub_.greeting;
            }
            if (hello) self->send(std::move(hello));
            self->read();
        });
    }

    void answer(const Refusal& refusal) {
        hub_.refuse("refused " + peer_ + " (" + std::to_string(refusal.status) + "): " + refusal.reason);
        response_.emplace(static_cast<http::status>(refusal.status), 11);
        response_->set(http::field::content_type, "text/plain; charset=utf-8");
        response_->set(http::field::connection, "close");
        if (refusal.status == 503) response_->set(http::field::retry_after, "2");
        if (refusal.status == 426) response_->set(http::field::upgrade, "websocket");
        response_->body() = refusal.reason + "\n";
        response_->prepare_payload();
        http::async_write(ws_.next_layer(), *response_, [self = shared_from_this()](beast::error_code, std::size_t) {
            beast::error_code ignored;
            self->ws_.next_layer().socket().shutdown(tcp::socket::shutdown_send, ignored);
        });
    }

    void leave() {
        if (!joined_) return;
        joined_ = false;
        hub_.sessions.erase(this);
        --hub_.connected;
    }
    void read() {
        ws_.async_read(buffer_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
            // Closed by the page, the connection dropped, or a message over maxMessage (which
            // Beast answers with a close, "message too big").
            if (ec) return self->leave();
            // A viewer has nothing to say: whoever sends data is not one.
            self->buffer_.consume(self->buffer_.size());
            ++self->hub_.closedForSending;
            self->hub_.refuse("closed " + self->peer_ + ": it sent data (a viewer sends none)");
            self->close(ws::close_reason(ws::close_code::policy_error, "a viewer sends no data"));
        });
    }
    void write() {
        ws_.async_write(net::buffer(*queue_.front()), [self = shared_from_this()](beast::error_code ec, std::size_t) {
            if (ec) return self->leave();
            ++self->hub_.sent;
            if (!self->queue_.empty()) self->queue_.pop_front();
            if (!self->queue_.empty()) self->write();
        });
    }

    ws::stream<beast::tcp_stream> ws_;
    Impl& hub_;
    std::string peer_ = "a client";
    beast::flat_buffer requestBuffer_;
    std::optional<http::request_parser<http::empty_body>> parser_;
    std::optional<http::response<http::string_body>> response_;
    beast::flat_buffer buffer_;
    std::deque<std::shared_ptr<const std::string>> queue_;
    bool joined_ = false, closing_ = false;
};

void Broadcaster::Impl::accept() {
    acceptor.async_accept([this](beast::error_code ec, tcp::socket s) {
        if (!acceptor.is_open() || ec == net::error::operation_aborted) return; // closed: shutting down
        if (ec) {
            // Out of descriptors (or memory) for a moment: wait, then go on accepting. The
            // connections waiting meanwhile stay in the kernel's queue.
            acceptRest = std::clamp(acceptRest * 2, std::chrono::milliseconds(10), std::chrono::milliseconds(1000));
            refuse("a connection could not be accepted (" + ec.message() + "); trying again in " + std::to_string(acceptRest.count()) + " ms");
            acceptTimer.expires_after(acceptRest);
            acceptTimer.async_wait([this](beast::error_code waited) {
                if (!waited) accept();
            });
            return;
        }
        acceptRest = std::chrono::milliseconds(0);
        ++accepted;
        // Beyond twice the clients served, not even a refusal is written: the descriptors and
        // memory a flood of connections would hold stay bounded.
        if (alive >= 2 * options.maxClients) {
            refuse("a connection closed unanswered: " + std::to_string(alive) + " clients are already connected or connecting");
            beast::error_code ignored;
            s.close(ignored);
        } else {
            std::make_shared<Session>(std::move(s), *this)->start();
        }
        accept();
    });
}

void Broadcaster::Impl::broadcast(std::shared_ptr<const std::string> text) {
    for (Session* s : std::set<Session*>(sessions)) s->send(text);
}

void Broadcaster::Impl::closeAll() {
    beast::error_code ignored;
    acceptor.close(ignored);
    acceptTimer.cancel();
    for (Session* s : std::set<Session*>(sessions)) s->close();
}

Broadcaster::Broadcaster(const std::string& host, unsigned short port, BroadcastOptions options) : impl_(std::make_shared<Impl>()) {
    impl_->options = std::move(options);
    impl_->options.maxClients = std::max<std::size_t>(1, impl_->options.maxClients);
    impl_->listenHost = host;
    beast::error_code ec;
    const auto address = net::ip::make_address(host, ec);
    if (ec) throw Error("'" + host + "' is not an IP address of this machine");
    const tcp::endpoint at{address, port};
    auto& a = impl_->acceptor;
    a.open(at.protocol(), ec);
    if (!ec) a.set_option(net::socket_base::reuse_address(true), ec);
    if (!ec) a.bind(at, ec);
    if (!ec) a.listen(net::socket_base::max_listen_connections, ec);
    if (ec) throw Error("cannot listen for web pages on " + host + ":" + std::to_string(port) + ": " + ec.message());
    impl_->port = a.local_endpoint(ec).port();
    impl_->accept();
    impl_->thread = std::thread([impl = impl_.get()] { impl->ioc.run(); });
}

Broadcaster::~Broadcaster() {
    // A clean close for every page (it sees code 1001, "going away"), given a moment.
    net::post(impl_->ioc, [impl = impl_.get()] { impl->closeAll(); });
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(500);
    while (impl_->connected > 0 && std::chrono::steady_clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    impl_->work.reset();
    impl_->ioc.stop();
    if (impl_->thread.joinable()) impl_->thread.join();
}

unsigned short Broadcaster::port() const { return impl_->port; }

void Broadcaster::setGreeting(std::string text) {
    auto g = std::make_shared<const std::string>(std::move(text));
    std::lock_guard lock(impl_->greetingMutex);
    impl_->greeting = std::move(g);
}

void Broadcaster::broadcast(std::string text) {
    auto msg = std::make_shared<const std::string>(std::move(text));
    net::post(impl_->ioc, [impl = impl_.get(), msg] { impl->broadcast(msg); });
}

BroadcastStats Broadcaster::stats() const {
    return {impl_->connected.load(), impl_->accepted.load(), impl_->sent.load(), impl_->dropped.load(), impl_->refused.load(), impl_->closedForSending.load()};
}

std::vector<std::string> Broadcaster::refusals() const {
    std::lock_guard lock(impl_->refusalsMutex);
    return {impl_->refusalReasons.begin(), impl_->refusalReasons.end()};
}

} // namespace chartoon::websocket
