# Thin fusion plugins over the algorithm libraries: the 3D range chain.
sfc_add_plugin(range-mesh SOURCES range_mesh.cpp LINK sfc::range sfc::geometry COMPONENT ranger3d)
sfc_add_plugin(segment SOURCES segment.cpp LINK sfc::geometry COMPONENT ranger3d)
sfc_add_plugin(superquadric-fit SOURCES superquadric_fit.cpp LINK sfc::superquadric COMPONENT ranger3d)
sfc_add_plugin(vehicle-model SOURCES vehicle_model.cpp LINK sfc::range sfc::vehicle COMPONENT ranger3d)
sfc_add_plugin(threat-check SOURCES threat_check.cpp LINK sfc::threat COMPONENT ranger3d)
