// The registry of the contact law's models: one line per model, by slot. Each line gives the
// model's C++ name (its value in the slot's enum, contact.hpp), its name in a scene
// (`contact: {cohesion: NAME}`), its documentation for `doe schema`, and the scene key of the one
// parameter it needs (> 0 when the model is chosen; "" for none). The scene's choices, their
// documentation, which keys belong to which model and the check that a chosen model has its
// parameter all come from here.
//
// To add a model: its file under models/ (slot_name.hpp: its stateless kernel, included by
// contact_laws.hpp in slot order) with a closed-form test (contact_test.cpp or engine_test.cpp), one
// line here, and its case where Engine dispatches on the slot (the pair model built in Engine's
// constructor, engine.cpp, and the passes, pair_forces.cpp and wall_forces.cpp); a new parameter
// key also needs its field in interaction_fields (scene_parts.cpp). A model with history (epsd2's
// spring) adds its fields to Engine::WallState and Engine::PairHistory (one 64-byte cache line,
// 4 bytes of it free: more costs every scene a second line per touching pair), its "may be loaded"
// flag to Engine::Contact (the 12 bytes the pair loop reads of every listed pair), its slots to the
// slot tables (output.cpp) with the restart format that first writes them, and resets them where
// the contact ends (gather_touching, the JKR tear-off, the wall pass).
//
// PTDOE_COHESION_MODEL(id, name, doc, parameter)
PTDOE_COHESION_MODEL(none, "none", "Hertz alone", "")
PTDOE_COHESION_MODEL(jkr, "jkr", "Johnson-Kendall-Roberts, seed 002's: attaches on touch, holds to the tear-off approach",
                     "work_of_adhesion")
PTDOE_COHESION_MODEL(sjkr, "sjkr", "LIGGGHTS's simplified JKR: an attraction k A on top of Hertz", "cohesion_energy_density")
PTDOE_COHESION_MODEL(dmt, "dmt", "Derjaguin-Muller-Toporov: a constant attraction 2 pi R* Gamma on top of Hertz while touching",
                     "work_of_adhesion")
// PTDOE_ROLLING_MODEL(id, name, doc, parameter)
PTDOE_ROLLING_MODEL(none, "none", "no rolling resistance", "")
PTDOE_ROLLING_MODEL(cdt, "cdt", "one constant torque mu_r R* F_n against the relative rotation (LIGGGHTS's)", "rolling_friction")
PTDOE_ROLLING_MODEL(edem, "edem",
                    "EDEM's standard, that of seed 002's EDEM runs: each particle's own torque mu_r R_i F_n against its own rotation",
                    "rolling_friction")
PTDOE_ROLLING_MODEL(epsd2, "epsd2",
                    "LIGGGHTS's elastic-plastic spring: a torque grown by k_t R*^2 per radian of relative rolling, held to mu_r R* F_n",
                    "rolling_friction")
