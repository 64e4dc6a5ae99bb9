#include <flexflight/master/fmi2_library.hpp>

#include <dlfcn.h>

namespace ff::master {

Fmi2Library::Fmi2Library(const std::filesystem::path& shared_library) : path_(shared_library) {
  if (!std::filesystem::exists(path_))
    throw ImportError("FMU binary " + path_.string() + " does not exist");
#ifdef FF_KEEP_FMUS_LOADED
  handle_ = dlopen(path_.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);  // sanitized build
#else
  handle_ = dlopen(path_.c_str(), RTLD_NOW | RTLD_LOCAL);
#endif
  if (handle_ == nullptr) {
    const char* why = dlerror();
    throw ImportError("cannot load " + path_.string() + ": " +
                      (why ? why : "unknown dlopen error"));
  }
  auto resolve = [&](auto*& slot, const char* name) {
    dlerror();
    void* sym = dlsym(handle_, name);
    if (sym == nullptr) {
      dlclose(handle_);
      handle_ = nullptr;
      throw ImportError(path_.string() + " does not export " + name);
    }
    slot = reinterpret_cast<std::remove_reference_t<decltype(slot)>>(sym);
  };
#define FF_RESOLVE(fn) resolve(api_.fn, #fn)
  FF_RESOLVE(fmi2GetTypesPlatform);
  FF_RESOLVE(fmi2GetVersion);
  FF_RESOLVE(fmi2SetDebugLogging);
  FF_RESOLVE(fmi2Instantiate);
  FF_RESOLVE(fmi2FreeInstance);
  FF_RESOLVE(fmi2SetupExperiment);
  FF_RESOLVE(fmi2EnterInitializationMode);
  FF_RESOLVE(fmi2ExitInitializationMode);
  FF_RESOLVE(fmi2Terminate);
  FF_RESOLVE(fmi2Reset);
  FF_RESOLVE(fmi2GetReal);
  FF_RESOLVE(fmi2GetInteger);
  FF_RESOLVE(fmi2GetBoolean);
  FF_RESOLVE(fmi2GetString);
  FF_RESOLVE(fmi2SetReal);
  FF_RESOLVE(fmi2SetInteger);
  FF_RESOLVE(fmi2SetBoolean);
  FF_RESOLVE(fmi2SetString);
  FF_RESOLVE(fmi2GetFMUstate);
  FF_RESOLVE(fmi2SetFMUstate);
  FF_RESOLVE(fmi2FreeFMUstate);
  FF_RESOLVE(fmi2SerializedFMUstateSize);
  FF_RESOLVE(fmi2SerializeFMUstate);
  FF_RESOLVE(fmi2DeSerializeFMUstate);
  FF_RESOLVE(fmi2GetDirectionalDerivative);
  FF_RESOLVE(fmi2SetRealInputDerivatives);
  FF_RESOLVE(fmi2GetRealOutputDerivatives);
  FF_RESOLVE(fmi2DoStep);
  FF_RESOLVE(fmi2CancelStep);
  FF_RESOLVE(fmi2GetStatus);
  FF_RESOLVE(fmi2GetRealStatus);
  FF_RESOLVE(fmi2GetIntegerStatus);
  FF_RESOLVE(fmi2GetBooleanStatus);
  FF_RESOLVE(fmi2GetStringStatus);
#undef FF_RESOLVE
}

Fmi2Library::~Fmi2Library() {
  if (handle_ != nullptr) dlclose(handle_);
}

}  // namespace ff::master
