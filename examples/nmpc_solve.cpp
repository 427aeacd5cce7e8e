// One NMPC solve: the actuation cost J_a (paper eq. 10) that the UAV model needs to follow a path, and what the
// solver predicts. Compare a straight line with the same line turning 90 degrees halfway.
#include <errt/errt.h>

#include <iostream>
#include <memory>
#include <vector>

namespace
{
    /** Points every 0.75 m (1.5 m/s at the default Ts = 0.5 s) along x, turning to +y after @p turnAfter. */
    std::vector<Eigen::Vector3d> path(int points, int turnAfter)
    {
        std::vector<Eigen::Vector3d> p{Eigen::Vector3d(0.0, 0.0, 1.5)};
        for (int i = 1; i < points; ++i)
            p.push_back(p.back() + (i <= turnAfter ? Eigen::Vector3d(0.75, 0, 0) : Eigen::Vector3d(0, 0.75, 0)));
        return p;
    }
}  // namespace

int main()
{
    auto model = std::make_shared<errt::UavModel>();  // the paper's 8-state UAV model, default constants
    errt::NmpcSolver solver(model);                   // n_p = 50, Ts = 0.5 s (the paper's), default weights

    const Eigen::VectorXd hover = model->restState(Eigen::Vector3d(0.0, 0.0, 1.5));  // at rest at the first point

    for (const auto &[name, turn] : {std::pair<const char *, int>{"straight", 1000}, {"90-degree turn", 10}})
    {
        const errt::NmpcSummary s = solver.solve(path(20, turn), hover);
        std::cout << name << ": " << s.briefReport() << "\n";
        std::cout << "  J_a = " << s.actuationCost << ", first input [T, phi_ref, theta_ref] = ["
                  << s.inputs.front().transpose() << "]\n";
        std::cout << "  predicted position after " << s.states.size() - 1 << " steps: ("
                  << s.states.back().head<3>().transpose() << "), path end (" << path(20, turn).back().transpose()
                  << ")\n";
    }
    return 0;
}
