#pragma once
// The one place a SUNDIALS CVODE or ARKODE return code is turned into a name. Every
// SUNDIALS call in ftaudit goes through cvode_name() / arkode_name() / cvode_ok(): a negative code is a
// failure (CV_TOO_MUCH_WORK, CV_ERR_FAILURE, CV_CONV_FAILURE, ...), 0 = CV_SUCCESS,
// 1 = CV_TSTOP_RETURN, 2 = CV_ROOT_RETURN (see cvode.h of SUNDIALS 6.4).
#include <string>

namespace ftaudit {

/// "CV_SUCCESS", "CV_TOO_MUCH_WORK", ... ("CV_UNKNOWN(<code>)" otherwise).
std::string cvode_name(int code);

/// The same for SUNDIALS ARKODE ("ARK_SUCCESS", "ARK_TOO_MUCH_WORK", ...; "ARK_UNKNOWN(<code>)").
std::string arkode_name(int code);

/// The name of a code numbered as CVODE's, for an integrator that is not CVODE but follows
/// its numbering (dopri5, radau5): cvode_name(code) with "CV_" replaced by the prefix and the
/// number appended, e.g. ("DOPRI5", -1) -> "DOPRI5_TOO_MUCH_WORK (-1)";
/// "<prefix>_UNKNOWN (<code>)" for a code CVODE does not define.
std::string cvode_numbered_name(const std::string& prefix, int code);

/// A CVODE/ARKODE error handler (CVodeSetErrHandlerFn, ERKStepSetErrHandlerFn) that
/// stores "module/function: message" in the std::string passed as its eh_data.
void store_sundials_message(int error_code, const char* module, const char* function, char* msg, void* string_ptr);

/// true for CV_SUCCESS, CV_TSTOP_RETURN, CV_ROOT_RETURN, CV_WARNING.
inline bool cvode_ok(int code) {
  return code >= 0;
}

}  // namespace ftaudit
