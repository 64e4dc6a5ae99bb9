// classify_errors: the master's exceptions as ScriptError with the exit codes
// of the flexflight command.
#pragma once

namespace ff::master {

template <class F>
auto classify_errors(F&& body) -> decltype(body()) {
  try {
    return body();
  } catch (const ScriptError&) {
    throw;
  } catch (const ssp::SspError& e) {
    throw ScriptError(3, e.what());
  } catch (const ImportError& e) {
    throw ScriptError(4, e.what());
  } catch (const FmuCallError& e) {
    throw ScriptError(4, e.what());
  } catch (const TrimSpecError& e) {
    throw ScriptError(2, e.what());
  } catch (const std::invalid_argument& e) {
    throw ScriptError(2, e.what());
  } catch (const std::exception& e) {
    throw ScriptError(1, e.what());
  }
}

}  // namespace ff::master
