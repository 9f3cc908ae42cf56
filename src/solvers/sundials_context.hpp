#pragma once
// The SUNDIALS context of one run (SUNContext_Create / SUNContext_Free), owned by RAII.
// A context that could not be created is null: ok() is false and the run reports a
// solver failure before any integration.
#include <sundials/sundials_context.h>

namespace ftaudit::sim {

class SundialsContext {
 public:
  SundialsContext() {
    if (SUNContext_Create(nullptr, &ctx_) != 0) ctx_ = nullptr;
  }
  ~SundialsContext() {
    if (ctx_) SUNContext_Free(&ctx_);
  }
  SundialsContext(const SundialsContext&) = delete;
  SundialsContext& operator=(const SundialsContext&) = delete;

  bool ok() const { return ctx_ != nullptr; }
  SUNContext get() const { return ctx_; }

 private:
  SUNContext ctx_ = nullptr;
};

}  // namespace ftaudit::sim
