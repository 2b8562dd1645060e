// Boost.Beast, kept in this one file: it is slow to compile and nothing else needs to see it.
// One io_context on one thread; each session writes one message at a time (Beast allows one
// outstanding write per stream) from its own queue, and reads only to notice a close.
#include <utility> // before Asio: Boost 1.74's awaitable.hpp uses std::exchange without it (g++ 12, C++20)

#include <chartoon/error.hpp>
#include <chartoon/websocket/broadcaster.hpp>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>

#include <atomic>
#include <chrono>
#include <deque>
#include <mutex>
#include <set>
#include <thread>

namespace chartoon::websocket {

namespace beast = boost::beast;
namespace ws = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;

namespace {
// A page that has not read this many messages is behind by seconds: what it has not been sent
// yet is dropped, oldest first, rather than held for it.
constexpr std::size_t maxQueued = 64;
} // namespace

class Broadcaster::Impl : public std::enable_shared_from_this<Broadcaster::Impl> {
public:
    class Session;

    // Declared before the io_context: sessions leave this set as the context destroys them.
    std::set<Session*> sessions;
    std::atomic<std::size_t> accepted{0}, sent{0}, dropped{0}, connected{0};
    std::mutex greetingMutex;
    std::shared_ptr<const std::string> greeting;

    net::io_context ioc{1};
    net::executor_work_guard<net::io_context::executor_type> work = net::make_work_guard(ioc);
    tcp::acceptor acceptor{ioc};
    std::thread thread;
    unsigned short port = 0;

    void accept();
    void broadcast(std::shared_ptr<const std::string> text);
    void closeAll();
};

class Broadcaster::Impl::Session : public std::enable_shared_from_this<Session> {
public:
    Session(tcp::socket s, Impl& hub) : ws_(std::move(s)), hub_(hub) {}
    ~Session() { leave(); }

    void start() {
        ws_.set_option(ws::stream_base::timeout::suggested(beast::role_type::server));
        ws_.async_accept([self = shared_from_this()](beast::error_code ec) {
            if (ec) return;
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

    void close() {
        if (closing_) return;
        closing_ = true;
        // The front may be being written: its bytes stay until the write is done.
        if (queue_.size() > 1) queue_.erase(queue_.begin() + 1, queue_.end());
        ws_.async_close(ws::close_code::going_away, [self = shared_from_this()](beast::error_code) { self->leave(); });
    }

private:
    void leave() {
        if (!joined_) return;
        joined_ = false;
        hub_.sessions.erase(this);
        --hub_.connected;
    }
    void read() {
        ws_.async_read(buffer_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
            if (ec) return self->leave(); // closed by the page, or the connection dropped
            self->buffer_.consume(self->buffer_.size()); // what a page says is not listened to
            self->read();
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
    beast::flat_buffer buffer_;
    std::deque<std::shared_ptr<const std::string>> queue_;
    bool joined_ = false, closing_ = false;
};

void Broadcaster::Impl::accept() {
    acceptor.async_accept([this](beast::error_code ec, tcp::socket s) {
        if (ec) return; // closed: shutting down
        ++accepted;
        std::make_shared<Session>(std::move(s), *this)->start();
        accept();
    });
}

void Broadcaster::Impl::broadcast(std::shared_ptr<const std::string> text) {
    for (Session* s : std::set<Session*>(sessions)) s->send(text);
}

void Broadcaster::Impl::closeAll() {
    beast::error_code ignored;
    acceptor.close(ignored);
    for (Session* s : std::set<Session*>(sessions)) s->close();
}

Broadcaster::Broadcaster(const std::string& host, unsigned short port) : impl_(std::make_shared<Impl>()) {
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
    return {impl_->connected.load(), impl_->accepted.load(), impl_->sent.load(), impl_->dropped.load()};
}

} // namespace chartoon::websocket
