#include "src/solvers/sundials_codes.hpp"

#include <arkode/arkode.h>
#include <cvode/cvode.h>

namespace ftaudit {

std::string cvode_name(int code) {
  switch (code) {
    case CV_SUCCESS:
      return "CV_SUCCESS";
    case CV_TSTOP_RETURN:
      return "CV_TSTOP_RETURN";
    case CV_ROOT_RETURN:
      return "CV_ROOT_RETURN";
    case CV_WARNING:
      return "CV_WARNING";
    case CV_TOO_MUCH_WORK:
      return "CV_TOO_MUCH_WORK";
    case CV_TOO_MUCH_ACC:
      return "CV_TOO_MUCH_ACC";
    case CV_ERR_FAILURE:
      return "CV_ERR_FAILURE";
    case CV_CONV_FAILURE:
      return "CV_CONV_FAILURE";
    case CV_LINIT_FAIL:
      return "CV_LINIT_FAIL";
    case CV_LSETUP_FAIL:
      return "CV_LSETUP_FAIL";
    case CV_LSOLVE_FAIL:
      return "CV_LSOLVE_FAIL";
    case CV_RHSFUNC_FAIL:
      return "CV_RHSFUNC_FAIL";
    case CV_FIRST_RHSFUNC_ERR:
      return "CV_FIRST_RHSFUNC_ERR";
    case CV_REPTD_RHSFUNC_ERR:
      return "CV_REPTD_RHSFUNC_ERR";
    case CV_UNREC_RHSFUNC_ERR:
      return "CV_UNREC_RHSFUNC_ERR";
    case CV_RTFUNC_FAIL:
      return "CV_RTFUNC_FAIL";
    case CV_NLS_INIT_FAIL:
      return "CV_NLS_INIT_FAIL";
    case CV_NLS_SETUP_FAIL:
      return "CV_NLS_SETUP_FAIL";
    case CV_CONSTR_FAIL:
      return "CV_CONSTR_FAIL";
    case CV_NLS_FAIL:
      return "CV_NLS_FAIL";
    case CV_MEM_FAIL:
      return "CV_MEM_FAIL";
    case CV_MEM_NULL:
      return "CV_MEM_NULL";
    case CV_ILL_INPUT:
      return "CV_ILL_INPUT";
    case CV_NO_MALLOC:
      return "CV_NO_MALLOC";
    case CV_BAD_K:
      return "CV_BAD_K";
    case CV_BAD_T:
      return "CV_BAD_T";
    case CV_BAD_DKY:
      return "CV_BAD_DKY";
    case CV_TOO_CLOSE:
      return "CV_TOO_CLOSE";
    case CV_VECTOROP_ERR:
      return "CV_VECTOROP_ERR";
    case CV_PROJ_MEM_NULL:
      return "CV_PROJ_MEM_NULL";
    case CV_PROJFUNC_FAIL:
      return "CV_PROJFUNC_FAIL";
    case CV_REPTD_PROJFUNC_ERR:
      return "CV_REPTD_PROJFUNC_ERR";
    case CV_CONTEXT_ERR:
      return "CV_CONTEXT_ERR";
    case CV_UNRECOGNIZED_ERR:
      return "CV_UNRECOGNIZED_ERR";
    default:
      return "CV_UNKNOWN(" + std::to_string(code) + ")";
  }
}

std::string cvode_numbered_name(const std::string& prefix, int code) {
  const std::string name = cvode_name(code);
  const std::string suffix = name.rfind("CV_UNKNOWN", 0) == 0 ? "UNKNOWN" : name.substr(3);
  return prefix + "_" + suffix + " (" + std::to_string(code) + ")";
}

void store_sundials_message(int, const char* module, const char* function, char* msg, void* string_ptr) {
  *static_cast<std::string*>(string_ptr) =
      std::string(module ? module : "") + "/" + (function ? function : "") + ": " + (msg ? msg : "");
}

std::string arkode_name(int code) {
  switch (code) {
    case ARK_SUCCESS:
      return "ARK_SUCCESS";
    case ARK_TSTOP_RETURN:
      return "ARK_TSTOP_RETURN";
    case ARK_ROOT_RETURN:
      return "ARK_ROOT_RETURN";
    case ARK_WARNING:
      return "ARK_WARNING";
    case ARK_TOO_MUCH_WORK:
      return "ARK_TOO_MUCH_WORK";
    case ARK_TOO_MUCH_ACC:
      return "ARK_TOO_MUCH_ACC";
    case ARK_ERR_FAILURE:
      return "ARK_ERR_FAILURE";
    case ARK_CONV_FAILURE:
      return "ARK_CONV_FAILURE";
    case ARK_LINIT_FAIL:
      return "ARK_LINIT_FAIL";
    case ARK_LSETUP_FAIL:
      return "ARK_LSETUP_FAIL";
    case ARK_LSOLVE_FAIL:
      return "ARK_LSOLVE_FAIL";
    case ARK_RHSFUNC_FAIL:
      return "ARK_RHSFUNC_FAIL";
    case ARK_FIRST_RHSFUNC_ERR:
      return "ARK_FIRST_RHSFUNC_ERR";
    case ARK_REPTD_RHSFUNC_ERR:
      return "ARK_REPTD_RHSFUNC_ERR";
    case ARK_UNREC_RHSFUNC_ERR:
      return "ARK_UNREC_RHSFUNC_ERR";
    case ARK_RTFUNC_FAIL:
      return "ARK_RTFUNC_FAIL";
    case ARK_LFREE_FAIL:
      return "ARK_LFREE_FAIL";
    case ARK_MASSINIT_FAIL:
      return "ARK_MASSINIT_FAIL";
    case ARK_MASSSETUP_FAIL:
      return "ARK_MASSSETUP_FAIL";
    case ARK_MASSSOLVE_FAIL:
      return "ARK_MASSSOLVE_FAIL";
    case ARK_MASSFREE_FAIL:
      return "ARK_MASSFREE_FAIL";
    case ARK_MASSMULT_FAIL:
      return "ARK_MASSMULT_FAIL";
    case ARK_CONSTR_FAIL:
      return "ARK_CONSTR_FAIL";
    case ARK_MEM_FAIL:
      return "ARK_MEM_FAIL";
    case ARK_MEM_NULL:
      return "ARK_MEM_NULL";
    case ARK_ILL_INPUT:
      return "ARK_ILL_INPUT";
    case ARK_NO_MALLOC:
      return "ARK_NO_MALLOC";
    case ARK_BAD_K:
      return "ARK_BAD_K";
    case ARK_BAD_T:
      return "ARK_BAD_T";
    case ARK_BAD_DKY:
      return "ARK_BAD_DKY";
    case ARK_TOO_CLOSE:
      return "ARK_TOO_CLOSE";
    case ARK_VECTOROP_ERR:
      return "ARK_VECTOROP_ERR";
    case ARK_NLS_INIT_FAIL:
      return "ARK_NLS_INIT_FAIL";
    case ARK_NLS_SETUP_FAIL:
      return "ARK_NLS_SETUP_FAIL";
    case ARK_NLS_SETUP_RECVR:
      return "ARK_NLS_SETUP_RECVR";
    case ARK_NLS_OP_ERR:
      return "ARK_NLS_OP_ERR";
    case ARK_INNERSTEP_ATTACH_ERR:
      return "ARK_INNERSTEP_ATTACH_ERR";
    case ARK_INNERSTEP_FAIL:
      return "ARK_INNERSTEP_FAIL";
    case ARK_OUTERTOINNER_FAIL:
      return "ARK_OUTERTOINNER_FAIL";
    case ARK_INNERTOOUTER_FAIL:
      return "ARK_INNERTOOUTER_FAIL";
    case ARK_POSTPROCESS_STEP_FAIL:
      return "ARK_POSTPROCESS_STEP_FAIL";
    case ARK_POSTPROCESS_STAGE_FAIL:
      return "ARK_POSTPROCESS_STAGE_FAIL";
    case ARK_USER_PREDICT_FAIL:
      return "ARK_USER_PREDICT_FAIL";
    case ARK_INTERP_FAIL:
      return "ARK_INTERP_FAIL";
    case ARK_INVALID_TABLE:
      return "ARK_INVALID_TABLE";
    case ARK_CONTEXT_ERR:
      return "ARK_CONTEXT_ERR";
    case ARK_UNRECOGNIZED_ERROR:
      return "ARK_UNRECOGNIZED_ERROR";
    default:
      return "ARK_UNKNOWN(" + std::to_string(code) + ")";
  }
}

}  // namespace ftaudit
