# Robot model tests (issue 3).
find_package(urdfdom REQUIRED)
rpc_add_test(test_model_vs_mujoco SOURCES test_model_vs_mujoco.cpp
             LIBS rpc_model rpc_sim_mujoco_model LABELS model)
rpc_add_test(test_model_properties SOURCES test_model_properties.cpp LIBS rpc_model LABELS model)
rpc_add_test(test_model_urdf SOURCES test_model_urdf.cpp LIBS rpc_model urdfdom::urdfdom_model
             LABELS model)
rpc_add_test(test_model_no_alloc SOURCES test_model_no_alloc.cpp
             LIBS rpc_model rpc_test_alloc_counter LABELS model)
rpc_add_test(test_mujoco_model_loader SOURCES test_mujoco_model_loader.cpp
             LIBS rpc_model rpc_sim_mujoco_model LABELS model)
rpc_add_test(test_limb_ik SOURCES test_limb_ik.cpp LIBS rpc_model rpc_test_alloc_counter LABELS model)
