// What the binding files share: numpy arrays from C++ containers, the InputError exception, and
// the hook that carries a Python progress callback and Ctrl-C into a long C++ call.
#pragma once

#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>

#include <array>
#include <atomic>
#include <chrono>
#include <functional>
#include <initializer_list>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "catena/workspace/step.hpp"

namespace catena::python {

namespace nb = nanobind;

template <class T>
using Array = nb::ndarray<nb::numpy, T>;

// Bad input: raised in Python as catena.InputError (a ValueError) with the CLI's one-line message.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A numpy array that owns `values` (moved to the heap), of the given shape (row-major).
template <class T>
Array<T> to_numpy(std::vector<T> values, std::initializer_list<std::size_t> shape) {
  auto* heap = new std::vector<T>(std::move(values));
  nb::capsule owner(heap, [](void* p) noexcept { delete static_cast<std::vector<T>*>(p); });
  return Array<T>(heap->data(), shape, owner);
}

// Booleans as a numpy bool array (std::vector<bool> has no data()).
inline Array<bool> to_numpy_bool(const std::vector<char>& flags) {
  bool* data = new bool[flags.size() + 1];
  for (std::size_t i = 0; i < flags.size(); ++i) data[i] = flags[i] != 0;
  nb::capsule owner(data, [](void* p) noexcept { delete[] static_cast<bool*>(p); });
  return Array<bool>(data, {flags.size()}, owner);
}

// Rows of equal length as a 2-D array (rows x width; width when there are no rows).
inline Array<double> rows_to_numpy(const std::vector<std::vector<double>>& rows, std::size_t width) {
  if (!rows.empty()) width = rows.front().size();
  std::vector<double> flat;
  flat.reserve(rows.size() * width);
  for (const auto& r : rows) {
    if (r.size() != width) throw std::runtime_error("ragged rows");
    flat.insert(flat.end(), r.begin(), r.end());
  }
  return to_numpy(std::move(flat), {rows.size(), width});
}

// A long C++ call made with the GIL released: the tracer and verify call `progress` and poll
// `cancelled`. Progress goes to the Python callback (with the GIL); the poll, on the calling
// thread at most every 50 ms, runs Python's signal handlers, so Ctrl-C (KeyboardInterrupt) stops
// the call at its next step. A Python exception in the callback stops it the same way. The
// std::functions handed to C++ hold only a pointer to this object: they may be copied without
// the GIL.
class Hook {
 public:
  explicit Hook(nb::object progress) : progress_(std::move(progress)) {}

  std::function<void(const std::string&, const std::string&)> progress() {
    if (progress_.is_none()) return {};
    return [this](const std::string& stage, const std::string& message) { call(stage, message); };
  }
  std::function<bool()> cancelled() {
    return [this] { return poll(); };
  }
  // After the call, with the GIL held: the Python exception that stopped it, if any.
  void rethrow() {
    if (error_) {
      nb::python_error e = std::move(*error_);
      error_.reset();
      throw e;
    }
  }

 private:
  void call(const std::string& stage, const std::string& message) {
    if (stop_) return;
    nb::gil_scoped_acquire gil;
    try {
      progress_(stage, message);
    } catch (nb::python_error& e) {
      error_.emplace(std::move(e));
      stop_ = true;
    }
  }
  bool poll() {
    if (stop_) return true;
    if (std::this_thread::get_id() != owner_) return false;
    const auto now = std::chrono::steady_clock::now();
    if (now < next_) return false;
    next_ = now + std::chrono::milliseconds(50);
    nb::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) {
      error_.emplace();  // fetches KeyboardInterrupt (or whatever the handler raised)
      stop_ = true;
    }
    return stop_;
  }

  nb::object progress_;
  std::thread::id owner_ = std::this_thread::get_id();
  std::chrono::steady_clock::time_point next_{};
  std::atomic<bool> stop_{false};
  std::optional<nb::python_error> error_;
};

// f() run with the GIL released, its progress and cancellation through `hook`: a call that the
// hook stopped raises what stopped it (KeyboardInterrupt, or the callback's exception).
template <class F>
auto run_released(Hook& hook, F&& f) -> decltype(f()) {
  std::optional<decltype(f())> result;
  {
    nb::gil_scoped_release release;
    try {
      result.emplace(f());
    } catch (const workspace::Cancelled&) {
    }
  }
  hook.rethrow();
  if (!result) throw std::runtime_error("the call was cancelled");
  return std::move(*result);
}

// Registration of each part of the module (one file each).
void bind_robot(nb::module_& m);
void bind_ik(nb::module_& m);
void bind_report(nb::module_& m);
void bind_trace(nb::module_& m);
void bind_verify(nb::module_& m);
void bind_paving(nb::module_& m);

}  // namespace catena::python
