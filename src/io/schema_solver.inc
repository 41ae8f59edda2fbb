/* tpjb io: the case section solver.newton, the limits of the mechanical
 * Newton iteration (tpjb_newton_params, bearing.h; docs/user/input.md,
 * docs/theory/equilibrium.md E2). Included by case_read.c into the solver
 * section's key table (uses its key machinery). */
#define NWT(name, field, lo, hi, fl)                                           \
  NUM(name, tpjb_newton_params, field, TPJB_QTY_NONE, lo, hi, fl)
static const key solver_newton_keys[] = {
    NWT("svd_cut", svd_cut, 0, 1, LO_OPEN | HI_OPEN),
    NWT("step_limit", step_limit, 0, 100, LO_OPEN),
    INT("stall_iterations", tpjb_newton_params, stall_iters, 1, 63, 0),
    NWT("stall_factor", stall_factor, 1, 1e12, 0),
    NWT("predict_step", predict_step, 0, 1000, 0),
    NWT("freeze_residual", freeze_residual, 0, 1, HI_OPEN),
    NWT("unloaded_tol", unloaded_tol, 0, 1, HI_OPEN),
    NWT("armijo", armijo, 0, 1, HI_OPEN)};
#undef NWT
static const section solver_newton_section =
    SECTION(solver_newton_keys, 0, NULL);
/* the entry of the solver section's table */
#define SOLVER_NEWTON_KEY                                                      \
  {"newton", read_map, offsetof(case_in, c.solver.newton), 0, TPJB_QTY_NONE,  \
   0, 0, &solver_newton_section}
