set(DEM_BASIC_SOURCES
  ForceResetter.cpp Ig2_Sphere_Sphere_ScGeom.cpp Ig2_Wall_Sphere_ScGeom.cpp Ip2_FrictMat_FrictMat_FrictPhys.cpp
  Ip2_RolFrictMat_RolFrictMat_RolFrictPhys.cpp Law2_ScGeom_FrictPhys_CundallStrack.cpp NewtonIntegrator.cpp
  RolFrictMat.cpp RollingResistanceLaw.cpp)
sudodem_add_plugin(dem-basic VERSION 1.0.0 SOURCES ${DEM_BASIC_SOURCES} Plugin.cpp)
