#include "tank_setup.h"
#include <seiche/sph/probes.h>
#include <chrono>
#include <iostream>
using namespace seiche::sph;
int main(int argc, char**argv){
  const double a = 0.05715, dx = a/ std::atof(argv[1]);
  FluidParameters prm; prm.particle_spacing = dx; prm.speed_of_sound = 10*std::sqrt(9.81*a); prm.alpha=0.01;
  RectangularTank tank; tank.length = 6*a; tank.height = 2*a;
  auto sph = testing::make_tank_simulation<2>(prm, tank, [&](const Eigen::Vector2d&p){return p[0] < -3*a + a && p[1] < a;});
  sph->initialize(0);
  auto t0 = std::chrono::steady_clock::now();
  std::cout << "N " << sph->n_particles() << " fluid " << sph->n_fluid_particles() << "\n";
  for (double T : {0.41,0.84,1.19,1.43,1.63,1.83,1.98,2.2,2.32,2.51,2.65,2.83,2.98,3.11,3.33}) {
    sph->advance_to(T*std::sqrt(a/(2*9.81)));
    std::cout << T << " " << surge_front_position(*sph, 0, -3*a)/a << " steps " << sph->n_steps() << " dt " << sph->last_time_step()<< "\n";
  }
  double w = std::chrono::duration<double>(std::chrono::steady_clock::now()-t0).count();
  std::cout << "Mps/s " << sph->n_particles()*sph->n_steps()/w/1e6 << " inter/part " << double(sph->n_interactions())/sph->n_particles() << "\n";
}
