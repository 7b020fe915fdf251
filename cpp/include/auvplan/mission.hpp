#pragma once
// The mission supervisor (paper Fig. 1, "shift control to the re-planner"): plan a route, plan and
// fly its legs one by one, and re-route from the current node when a leg took longer than
// expected. It can run a whole simulated mission, or be driven a leg at a time by vehicle
// software that reports the leg time it measured.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Cholesky>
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
    ReroutePolicy policy = ReroutePolicy::Robust;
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
    /// Robust policy: a leg's time is its time in the planning field times exp(bias + error): the
    /// bias one per mission (how wrong the forecast is along the routes flown, shared by its legs),
    /// the error per leg. With forecast members (the constructor's `forecast_members`) a leg's
    /// error is what the members say of it (their spread, correlated along a path as the members
    /// are) plus an unresolved part of sd `unresolved_sd`, independent per leg; without members it
    /// is independent per leg with sd `leg_error_sd`. The bias is learnt from the legs flown (a
    /// normal-normal update from a prior of mean 0 and sd `bias_prior_sd`), and so is a factor on
    /// the error's spread (from the legs that came in slower than the learnt mean, three legs'
    /// worth of prior at 1).
    double bias_prior_sd = 0.02;
    double leg_error_sd = 0.06;
    double unresolved_sd = 0.01;
    /// Robust policy: a part of each leg's error in seconds, not in proportion to its time (the
    /// local path's shape at its ends, which the straight legs the members time do not have): on
    /// a leg of a minute or two it is most of the error. Independent per leg, with or without
    /// members.
    double unresolved_seconds = 2.0;
    /// Robust policy: the way home (the next leg, then the most robust path to the target) must
    /// fit the remaining time at this many standard deviations of its predicted log time above its
    /// mean.
    double robust_sigmas = 3.0;
    /// Robust policy: re-plan when the rest of the route at the learnt mean error leaves this many
    /// seconds more (to buy nodes) or less (to plan the end again) than it was planned to leave.
    double robust_slack = 30.0;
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
    ReroutePolicy policy = ReroutePolicy::Robust;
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
    /// The supervisor plans in `planning_field`; graph and field must outlive it. The robust
    /// policy also reads `forecast_members` (an ensemble forecast's members, or perturbed copies of
    /// the forecast: ensemble_forecast()), here only: what each says of each edge's time is the
    /// forecast's uncertainty there.
    MissionSupervisor(const OperatingGraph& graph, const CurrentField& planning_field, const Vehicle& vehicle,
                      double battery_time, int start, int target, MissionOptions options = {},
                      const std::vector<const CurrentField*>& forecast_members = {});
    /// How many forecast members the robust policy reads (0: none given, or another policy).
    int n_forecast_members() const { return static_cast<int>(member_log_ratios_.size()); }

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
    /// Robust policy: whether the leg from -> next, then the most robust path home from next (on
    /// edges not flown), fits time_left at the pessimistic quantile.
    bool way_home_fits(int from, int next, double time_left) const;
    /// Robust policy: that way home's time at the quantile (inf: none), also_flown edges blocked.
    double way_home_time(int from, int next, const std::vector<int>& also_flown) const;
    /// Robust policy: flown at the mean error `mean`, by how much the route's way-home tests after
    /// its first leg would fail at worst (s; <= 0: none fails).
    double route_deficit(const std::vector<int>& route, double time_left, double mean) const;
    void finish(MissionStatus status, const std::string& message);
    double remaining() const;
    double leg_expected_time(int from, int to) const;
    /// The time kept back from plans: the reserve under the reserve policy until a plan needed it.
    double reserve_kept() const;
    /// What expected times are scaled by: 1 under the paper policy; the margin times the learnt
    /// bias under the reserve policy, until a plan needed it given up; under the robust policy
    /// the factor the last route was planned with (the learnt mean error).
    double forecast_factor() const;
    /// Robust policy: the learnt error model: the bias's posterior mean and variance, and the factor
    /// on the legs' error variance.
    struct ErrorModel {
        double mean, variance, spread;
    };
    ErrorModel error_model() const;
    /// Robust policy: reads the members' edge times (constructor).
    void read_members(const std::vector<const CurrentField*>& members);
    /// exp(the learnt bias's mean): what the robust policy scales expected times by.
    double robust_mean_factor() const;
    /// Robust policy: a leg's error variance before the learnt spread (the members' variance plus
    /// the unresolved part, or leg_error_sd^2 without members), inf where a member cannot fly it.
    double leg_error_variance(int from, int to) const;
    /// Robust policy: the time of the path `nodes` at robust_sigmas standard deviations of its
    /// predicted log time above its mean, each leg at its local path's time in the planning field.
    double path_quantile(const std::vector<int>& nodes) const;
    /// A planned local path's time as it would be flown (feasible or breaking a limit), else 0.
    static double flown_path_time(const LocalPath& path);
    /// The local path of the leg from -> to in the planning field; a path past the data's times
    /// (DataTimesError) is an unreachable one with an infinite time.
    LocalPath plan_leg(int from, int to, const LocalPathOptions& options) const;
    /// The local path's time of the leg from -> to in the planning field (planned once, cached).
    double leg_path_time(int from, int to) const;
    /// The expected time (unscaled) of a route from index `from` on, and of one leg.
    double rest_time(const std::vector<int>& route, std::size_t from) const;
    double raw_leg_time(int from, int to) const;
    /// The edge of the leg from -> to and its direction (0: as stored, 1: reversed): where the
    /// leg's time is in the (edges x 2) tables.
    std::pair<int, int> directed_edge(int from, int to) const;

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
    /// Robust policy: per member, log(member's edge time / t_ij) less the members' mean (t_ij
    /// includes it), per edge direction; the flown legs' errors; the local path times of legs
    /// looked at, and their compute time.
    std::vector<Eigen::MatrixX2d> member_log_ratios_;
    Eigen::MatrixX2d member_mean_;
    /// Robust policy: the predictive (Student-t) widening of the members' sd at robust_sigmas.
    double member_widening_ = 1.0;
    struct FlownError {
        double variance = 0.0;    ///< the leg's error variance before the learnt spread
        double seconds = 0.0;     ///< its unresolved_seconds part, (unresolved_seconds / planned)^2
        double error = 0.0;       ///< log(flown / planned) less the members' mean
        Eigen::VectorXd members;  ///< each member's (centred) log ratio on the leg
    };
    std::vector<FlownError> flown_errors_;
    /// The flown legs' errors as one Gaussian (the bias, the members' covariance, the unresolved
    /// part), factorised once per leg flown: what every path's prediction is conditioned on.
    struct Conditioning {
        std::size_t legs = static_cast<std::size_t>(-1);
        double spread = 1.0, bias_mean = 0.0, bias_variance = 0.0;
        Eigen::MatrixXd members;  ///< members x flown legs: their log ratios
        Eigen::LDLT<Eigen::MatrixXd> covariance;
        Eigen::VectorXd weights;  ///< covariance^-1 errors
    };
    mutable Conditioning conditioning_;
    const Conditioning& conditioning() const;
    mutable std::map<std::pair<int, int>, double> leg_path_times_;
    mutable double leg_path_compute_ = 0.0;
    double robust_factor_ = 1.0;    ///< robust: the factor the route flown was planned with
    double planned_slack_ = 0.0;    ///< robust: the time the route flown was planned to leave at the mean (s)
    std::string margin_note_;       ///< what the last plan had to give up, for its re-route record
    double last_budget_ = 0.0;    ///< the budget the last plan was given (s)
    bool has_path_ = false;
    bool finished_ = false;
    bool past_data_noted_ = false;
    LocalPath next_path_;
    MissionReport report_;
};

}  // namespace auvplan
