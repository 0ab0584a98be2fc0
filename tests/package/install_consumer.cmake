# Installs the build in BUILD_DIR into WORK_DIR/prefix, configures and builds EXAMPLES_DIR
# against it, with the README's C++ quick start, and runs the examples; the installed CLI finds
# the installed figure script. Any failing step fails the test.
file(REMOVE_RECURSE ${WORK_DIR})
include(${CMAKE_CURRENT_LIST_DIR}/../support/run_step.cmake)
step(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix)
# No -march (nor any other flag): the arm example must work with the compiler's defaults.
# The README's first C++ block, as written there, so that the README cannot show code that fails.
file(READ ${EXAMPLES_DIR}/../README.md readme)
string(FIND "${readme}" "```cpp\n" begin)
if(begin EQUAL -1)
  message(FATAL_ERROR "README.md has no ```cpp block")
endif()
math(EXPR begin "${begin} + 7")
string(SUBSTRING "${readme}" ${begin} -1 readme)
string(FIND "${readme}" "```" end)
string(SUBSTRING "${readme}" 0 ${end} readme_example)
file(WRITE ${WORK_DIR}/readme_example.cpp "${readme_example}")
step(${CMAKE_COMMAND} -S ${EXAMPLES_DIR} -B ${WORK_DIR}/build -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS="
     -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DREADME_EXAMPLE=${WORK_DIR}/readme_example.cpp)
step(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
step(${WORK_DIR}/build/readme_example)
step(${WORK_DIR}/build/plan_one_query)
step(${WORK_DIR}/build/arm_check_and_plan)
step(${WORK_DIR}/build/custom_checker)
# The installed FR3 model and a MoveIt scene and request from the tests' data.
step(${WORK_DIR}/build/arm_plan ${WORK_DIR}/prefix/share/replan/robots/fr3/fr3.urdf
     ${WORK_DIR}/prefix/share/replan/robots/fr3/fr3.srdf ${EXAMPLES_DIR}/../tests/data/mbm_fr3/post/scene0001.yaml
     ${EXAMPLES_DIR}/../tests/data/mbm_fr3/post/request0001.yaml)

# One run of EXPERIMENT and its report with a stand-in python (echo), which writes the command
# it was given, the figure script first, into figures.log.
set(cli ${WORK_DIR}/prefix/bin/replan)
step(${cli} experiment run ${EXPERIMENT} --db ${WORK_DIR}/one.sqlite --shard 1/32 --quiet)
step(${CMAKE_COMMAND} -E env --unset=REPLAN_FIGURES_SCRIPT
     ${cli} experiment report ${WORK_DIR}/one.sqlite --out ${WORK_DIR}/report --python /bin/echo --quiet)
file(READ ${WORK_DIR}/report/figures/figures.log log)
string(FIND "${log}" "/share/replan/figures.py " installed)
if(installed EQUAL -1)
  message(FATAL_ERROR "the installed CLI did not run the installed figures.py: ${log}")
endif()
# The installed Python package, from its site directory alone (not the build tree): import it,
# plan one run, check an arm configuration.
if(PYTHON)
  file(WRITE ${WORK_DIR}/check_python.py [=[
import sys
import numpy as np
import replan
assert replan.__file__.startswith(sys.argv[1]), replan.__file__
w = replan.World.builtin("wall-gap")
r = replan.simulate_run(w, replan.Planner("rrt-connect"), budget=0.01, seed=1)
assert r.success, r
c = replan.Checker(replan.Robot.fr3(), replan.Environment())
assert c.validate_batch(np.zeros((4, 7))).shape == (4,)
print("installed python module:", replan.__version__, r)
]=])
  step(${CMAKE_COMMAND} -E env PYTHONPATH=${WORK_DIR}/prefix/${PYTHON_SITE} PYTHONDONTWRITEBYTECODE=1
       ${PYTHON} ${WORK_DIR}/check_python.py ${WORK_DIR}/prefix/)
endif()
