# CoACD (approximate convex decomposition, the `coacd` distribution on PyPI) for collision
# meshes that are not convex. Its wheel ships lib_coacd.so with a C entry point; the library
# loads it at run time (dlopen) when a mesh needs decomposing, so CoACD is needed only then.
# Sets JIST_COACD_LIBRARY to the lib_coacd.so of JIST_PYTHON's coacd (empty when absent);
# $JIST_COACD_LIBRARY at run time names another copy of the same version.

set(JIST_COACD_VERSION "1.0.14")  # the C entry point's signature is this version's (requirements.txt)
execute_process(
  COMMAND "${JIST_PYTHON}" -c
    "import glob, os, importlib.metadata as m, importlib.util as u; s = u.find_spec('coacd'); d = os.path.dirname(s.origin); print(m.version('coacd')); print(sorted(glob.glob(os.path.join(d, 'lib_coacd*')))[0])"
  RESULT_VARIABLE _jist_coacd_status
  OUTPUT_VARIABLE _jist_coacd_out
  ERROR_QUIET
  OUTPUT_STRIP_TRAILING_WHITESPACE)
set(JIST_COACD_LIBRARY "")
if(_jist_coacd_status EQUAL 0)
  string(REPLACE "\n" ";" _jist_coacd_lines "${_jist_coacd_out}")
  list(GET _jist_coacd_lines 0 _jist_coacd_found_version)
  list(GET _jist_coacd_lines 1 _jist_coacd_library)
  if(_jist_coacd_found_version VERSION_EQUAL JIST_COACD_VERSION)
    set(JIST_COACD_LIBRARY "${_jist_coacd_library}")
    message(STATUS "CoACD ${JIST_COACD_VERSION}: ${JIST_COACD_LIBRARY}")
  else()
    message(WARNING "coacd ${_jist_coacd_found_version} of '${JIST_PYTHON}' is not "
                    "${JIST_COACD_VERSION}: non-convex collision meshes will be refused")
  endif()
else()
  message(STATUS "CoACD: not found in '${JIST_PYTHON}' (non-convex collision meshes will be "
                 "refused; requirements.txt pins coacd==${JIST_COACD_VERSION})")
endif()
