#pragma once
// The mission supervisor (paper Fig. 1, "shift control to the re-planner"): plan a route, plan and
// fly its legs one by one, and re-route from the current node when a leg took longer than
// expected. It can run a whole simulated mission, or be driven a leg at a time by vehicle
// software that reports the leg time it measured.
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "auvplan/current.hpp"
#include "auvplan/graph.hpp"
#include "auvplan/local_planner.hpp"
#include "auvplan/route_planner.hpp"
#include "auvplan/vehicle.hpp"

namespace auvplan {

/// When the supervisor re-plans.
enum class ReroutePolicy {
    Paper,    ///< only when a leg overran its expected time (T_℘ > t_ij), as in Fig. 1
    Reserve,  ///< whenever the rest of the route no longer fits the remaining time minus a reserve,
              ///< and when legs came in early by enough to buy more nodes
    Robust,   ///< routes fill the battery at the forecast error learnt from the legs flown, and every
              ///< leg keeps a way home that fits at a pessimistic quantile; re-plans when either fails,
              ///< or when the rest leaves slack
};
ReroutePolicy reroute_policy_from_string(const std::string& name);
std::string to_string(ReroutePolicy policy);

struct MissionOptions {
    /// The route planner's options; a mission's routes default to the score_fill objective (the
    /// most node score, then the battery filled: the paper's missions end with little time left).
    RoutePlannerOptions route = [] {
        RoutePlannerOptions o;
        o.objective = RouteObjective::ScoreFill;
        return o;
    }();
    LocalPathOptions path;
    /// How the expected leg times t_ij are computed (physical: straight legs through the field).
    CostModel edge_cost_model = CostModel::Physical;
    ReroutePolicy policy = ReroutePolicy::Paper;
    /// Reserve policy: seconds kept back from every plan's budget.
    double reserve = 300.0;
    /// Reserve policy: re-plan when legs came in early by at least this many seconds in total.
    double early_gain = 300.0;
    /// Reserve policy: expected times are scaled by 1 + forecast_margin (a forecast error grows
    /// with the time flown through it, which a fixed reserve does not) ...
    double forecast_margin = 0.03;
    /// ... and by the bias the legs flown so far showed: their flown time over their planned
    /// time (never below 1), so that a forecast that proved optimistic is not trusted again.
    bool learn_forecast_error = true;
    /// Robust policy: a leg's time is its expected time t_ij times exp(bias + noise), the bias
    /// one per mission (how wrong the forecast is along the routes flown) and the noise one per
    /// leg, of variance inversely proportional to the leg's time (errors build up along a path);
    /// both are learnt from the legs flown (a normal-normal Bayesian update of the bias, the
    /// noise from the slow legs' residuals), starting from these prior standard deviations (the
    /// noise's for a leg of 600 s).
    double bias_prior_sd = 0.05;
    double leg_error_sd = 0.05;
    /// Robust policy: the way home (the next leg, then the fastest path to the target) must fit
    /// the remaining time at this many standard deviations of its predicted log time (the bias's
    /// uncertainty and the legs' spread) above its mean.
    double robust_sigmas = 4.0;
    /// Robust policy: re-plan to buy nodes when the rest of the route at the learnt mean error
    /// leaves at least this many seconds of the battery unused.
    double robust_slack = 60.0;
    /// Charge the planners' compute time against the battery.
    bool charge_compute_time = false;
    /// Paper policy: a leg is late (and the route re-planned) when it took more than its expected
    /// time plus this many seconds; a second or so of overrun changes no plan, and re-planning for
    /// it only costs compute time.
    double reroute_tolerance = 1.0;
    void validate() const;
};

struct LegRecord {
    int from = 0, to = 0;
    double expected_time = 0.0;  ///< t_ij (s)
    double actual_time = 0.0;    ///< T_℘ as flown (s)
    double planned_time = 0.0;   ///< the local path's time in the planning field (s)
    double start_time = 0.0;     ///< mission time when the leg began (s)
    double compute_time = 0.0;   ///< local path planning wall time (s)
    LocalPathStatus path_status = LocalPathStatus::Feasible;
    Eigen::MatrixX3d path;       ///< the flown path's samples
};

struct RerouteRecord {
    int at_node = 0;
    std::string reason;
    std::vector<int> old_route, new_route;  ///< from at_node on
    double remaining_time = 0.0;            ///< budget given to the re-plan (s)
    double compute_time = 0.0;              ///< s
};

enum class MissionStatus {
    Completed,         ///< the target was reached within the battery
    BatteryExhausted,  ///< the battery ran out (or no route fits the remaining time) before the target
    InfeasibleStart,   ///< no route from the start fits the battery at all
    InProgress,        ///< not over yet: report() between legs, or after run() stopped on an error
    Aborted,           ///< the vehicle was lost or aborted the mission (abort(); a fleet's event)
};
std::string to_string(MissionStatus status);

struct MissionReport {
    MissionStatus status = MissionStatus::InfeasibleStart;
    std::string message;
    ReroutePolicy policy = ReroutePolicy::Paper;
    std::vector<LegRecord> legs;
    std::vector<RerouteRecord> reroutes;
    std::vector<int> visited;       ///< nodes in the order reached, start first
    std::vector<int> first_route;   ///< the route planned at the start
    double battery_time = 0.0;      ///< T_τ (s)
    double route_time = 0.0;        ///< Σ T_℘ flown (s)
    double remaining_time = 0.0;    ///< battery left (s): T_τ - route time (- compute time when charged)
    double route_compute_time = 0.0;  ///< s, initial plan and re-plans
    double path_compute_time = 0.0;   ///< s
    double compute_time = 0.0;        ///< s, both
    double mission_cost = 0.0;      ///< eq. 8 on the flown time plus Σ compute time
    double score = 0.0;             ///< the scores of the distinct nodes visited
    /// What the operator should know about the plan's inputs: e.g. that the mission ran past the
    /// current data's last time and the field held its last snapshot (out_of_domain = 'clamp').
    std::vector<std::string> warnings;
    /// The edge directions that cannot be flown (land, obstacles, a current the vehicle cannot
    /// beat): the route planner never uses them; each with its reason (one warning sums them up).
    std::vector<DroppedEdge> dropped_edges;
};

class MissionSupervisor {
public:
    /// The supervisor plans in `planning_field`; graph and field must outlive it.
    MissionSupervisor(const OperatingGraph& graph, const CurrentField& planning_field, const Vehicle& vehicle,
                      double battery_time, int start, int target, MissionOptions options = {});

    /// True when the target is reached or nothing more can be flown.
    bool done() const;
    /// The node the vehicle is at, and the route it follows from there on.
    int current_node() const { return current_; }
    const std::vector<int>& planned_route() const { return route_; }
    /// The local path of the next leg (planned in the planning field, leaving at the current
    /// mission time). Calling it again without report_leg re-plans the same leg.
    const LocalPath& plan_next_leg();
    /// The vehicle flew the next leg in `measured_time` seconds (plan_next_leg first). Re-routes
    /// as the policy says.
    void report_leg(double measured_time);
    /// The report so far (final once done()).
    MissionReport report() const;

    /// A whole simulated mission: each leg's path is flown through `truth` (evaluate_path).
    MissionReport run(const CurrentField& truth);

    // Hooks for a fleet (FleetSupervisor), called between legs.
    /// Nodes other vehicles serve or have collected: this vehicle's plans count them as collected
    /// (it may pass them, it does not go for them).
    void set_claimed(std::vector<int> nodes) { claimed_ = std::move(nodes); }
    /// The route ahead: from the current node to the target.
    std::vector<int> route_ahead() const;
    /// The mission time flown so far (s).
    double clock() const { return clock_; }
    /// The request a re-plan from here makes: from the current node, the time left less what the
    /// policy keeps back, the expected times scaled by the policy's forecast factor, the flown
    /// edges removed, the visited and claimed nodes collected.
    RouteRequest replan_request() const;
    /// Follows `route` from the current node on (a fleet's allocation), recorded as a re-route
    /// with `reason`. Refused (false, the route ahead kept) when it is not a valid route for
    /// replan_request() or, under the robust policy, its first leg leaves no way home.
    bool follow(const std::vector<int>& route, const std::string& reason);
    /// Re-plans from the current node now, e.g. when other vehicles offered their nodes.
    void reroute(const std::string& reason);
    /// Ends the mission here: the vehicle is lost or aborts (status aborted, the message says why).
    void abort(const std::string& reason);

private:
    void replan(const std::string& reason);
    /// Under OutOfDomain::Error, a DomainError when [0, battery_time] is not inside the data's times.
    static void require_data_times(const CurrentField& field, double battery_time, const char* which);
    /// A warning, once, when a leg ran past the planning field's last time (clamp or zero policy).
    void note_past_data(double leg_start, double leg_end, int from, int to);
    /// A route from `node` to the target in `time_left` (less the reserve under the reserve
    /// policy), flown edges removed, visited nodes collected, expected times scaled by the learnt
    /// forecast factor; when nothing fits and may_spend_margins, the reserve and then the factor
    /// are given up. The compute time of every attempt is booked.
    Route plan_from(int node, double time_left, bool may_spend_margins = true);
    /// Robust policy: a route from `node` that fills time_left at the learnt mean error and whose
    /// first leg keeps a way home at the pessimistic quantile (way_home_fits); else the fastest way
    /// home (at the start only if it keeps one itself). attempt(budget, factor, first_legs) plans
    /// with the expected times times factor and without the edges first_legs.
    Route plan_robust(int node, double time_left, bool may_spend_margins,
                      const std::function<Route(double, double, const std::vector<int>&)>& attempt);
    /// Robust policy: whether the leg from -> next, then the fastest path home from next on edges
    /// not flown, fits time_left at the pessimistic quantile.
    bool way_home_fits(int from, int next, double time_left) const;
    void finish(MissionStatus status, const std::string& message);
    double remaining() const;
    double leg_expected_time(int from, int to) const;
    /// The time kept back from plans: the reserve under the reserve policy until a plan needed it.
    double reserve_kept() const;
    /// What expected times are scaled by: 1 under the paper policy; the margin times the learnt
    /// bias under the reserve policy, until a plan needed it given up; under the robust policy
    /// the factor the last route was planned with (the learnt mean error).
    double forecast_factor() const;
    /// Robust policy: the learnt error model (the bias's posterior mean and variance; kappa, a
    /// path's noise variance times its time) and the factor exp(mean + sigmas * sd) for a path of
    /// `path_time` seconds, sd^2 = variance + kappa / path_time.
    struct ErrorModel {
        double mean, variance, kappa;
    };
    ErrorModel error_model() const;
    double robust_factor(double path_time, double sigmas) const;
    /// The expected time (unscaled) of a route from index `from` on, and of one leg.
    double rest_time(const std::vector<int>& route, std::size_t from) const;
    double raw_leg_time(int from, int to) const;

    const OperatingGraph& graph_;
    const CurrentField& field_;
    Vehicle vehicle_;
    int start_, target_;
    MissionOptions options_;
    RoutePlanner route_planner_;
    Eigen::MatrixX2d edge_times_;
    std::vector<int> route_;  ///< from the current node to the target
    std::size_t next_ = 0;    ///< index in route_ of the current node
    int current_;
    double clock_ = 0.0;      ///< mission time flown (s)
    double early_ = 0.0;      ///< time gained on legs since the last re-plan (s)
    std::vector<int> removed_;
    std::vector<int> claimed_;  ///< nodes other vehicles of a fleet serve or have collected
    bool reserve_spent_ = false;  ///< a plan needed the reserve
    double flown_planned_ = 0.0, flown_measured_ = 0.0;  ///< Σ planned and Σ flown leg times (s)
    bool factor_spent_ = false;     ///< a plan needed the forecast factor given up
    std::vector<std::pair<double, double>> flown_log_ratios_;  ///< robust: (t_ij, log(flown / t_ij)) per leg
    double robust_factor_ = 1.0;    ///< robust: the factor the route flown was planned with
    std::string margin_note_;       ///< what the last plan had to give up, for its re-route record
    double last_budget_ = 0.0;    ///< the budget the last plan was given (s)
    bool has_path_ = false;
    bool finished_ = false;
    bool past_data_noted_ = false;
    LocalPath next_path_;
    MissionReport report_;
};

}  // namespace auvplan
