#include "auvplan/mission.hpp"

#include <cmath>
#include <functional>
#include <limits>
#include <set>
#include <stdexcept>

#include "auvplan/detail/check.hpp"
#include "auvplan/detail/student_t.hpp"
#include "auvplan/error.hpp"

namespace auvplan {

ReroutePolicy reroute_policy_from_string(const std::string& name) {
    if (name == "paper") return ReroutePolicy::Paper;
    if (name == "reserve") return ReroutePolicy::Reserve;
    if (name == "robust") return ReroutePolicy::Robust;
    detail::fail_argument("policy", "'" + name + "'", "unknown re-routing policy; known: 'paper', 'reserve', 'robust'");
}

std::string to_string(ReroutePolicy policy) {
    switch (policy) {
        case ReroutePolicy::Paper: return "paper";
        case ReroutePolicy::Reserve: return "reserve";
        case ReroutePolicy::Robust: return "robust";
    }
    return "unknown";
}

std::string to_string(MissionStatus status) {
    switch (status) {
        case MissionStatus::Completed: return "completed";
        case MissionStatus::BatteryExhausted: return "battery_exhausted";
        case MissionStatus::InfeasibleStart: return "infeasible_start";
        case MissionStatus::InProgress: return "in_progress";
        case MissionStatus::Aborted: return "aborted";
    }
    return "unknown";
}

void MissionOptions::validate() const {
    route.validate();
    path.validate();
    detail::require_non_negative("reserve", reserve);
    detail::require_non_negative("early_gain", early_gain);
    detail::require_non_negative("forecast_margin", forecast_margin);
    detail::require_non_negative("reroute_tolerance", reroute_tolerance);
    detail::require_finite("reroute_tolerance", reroute_tolerance);
    detail::require_non_negative("bias_prior_sd", bias_prior_sd);
    detail::require_finite("bias_prior_sd", bias_prior_sd);
    detail::require_positive("leg_error_sd", leg_error_sd);
    detail::require_finite("leg_error_sd", leg_error_sd);
    detail::require_non_negative("unresolved_sd", unresolved_sd);
    detail::require_finite("unresolved_sd", unresolved_sd);
    detail::require_non_negative("unresolved_seconds", unresolved_seconds);
    detail::require_finite("unresolved_seconds", unresolved_seconds);
    detail::require_non_negative("robust_sigmas", robust_sigmas);
    detail::require_finite("robust_sigmas", robust_sigmas);
    detail::require_non_negative("robust_slack", robust_slack);
}

MissionSupervisor::MissionSupervisor(const OperatingGraph& graph, const CurrentField& planning_field,
                                     const Vehicle& vehicle, double battery_time, int start, int target,
                                     MissionOptions options, const std::vector<const CurrentField*>& forecast_members)
    : graph_(graph),
      field_(planning_field),
      vehicle_(vehicle),
      start_(start),
      target_(target),
      options_(std::move(options)),
      route_planner_(options_.route),
      current_(start) {
    options_.validate();
    vehicle_.validate();
    detail::require_positive("battery_time", battery_time);
    report_.battery_time = battery_time;
    report_.policy = options_.policy;
    report_.status = MissionStatus::InProgress;
    report_.visited = {start};
    require_data_times(field_, battery_time, "planning_field");
    edge_times_ = expected_edge_times(graph_, vehicle_, options_.edge_cost_model, &field_);
    report_.dropped_edges = dropped_edges(graph_, edge_times_, vehicle_, &field_);
    member_mean_ = Eigen::MatrixX2d::Zero(edge_times_.rows(), 2);
    if (options_.policy == ReroutePolicy::Robust && !forecast_members.empty()) read_members(forecast_members);
    if (!report_.dropped_edges.empty()) {
        const DroppedEdge& d = report_.dropped_edges.front();
        report_.warnings.push_back(std::to_string(report_.dropped_edges.size()) + " of " +
                                   std::to_string(2 * graph_.n_edges()) +
                                   " edge directions cannot be flown and are not used (report.dropped_edges lists "
                                   "each with its reason); the first, " + std::to_string(d.from_node) + " -> " +
                                   std::to_string(d.to_node) + ": " + d.reason);
    }
    // At the start nothing is lost by not setting out: the reserve is kept strictly.
    const Route route = plan_from(start, battery_time, /*may_spend_margins=*/false);
    if (route.status != RouteStatus::Feasible) {
        report_.status = MissionStatus::InfeasibleStart;
        report_.message = route.message + (reserve_kept() > 0.0 ? " (the battery less the " +
                                                                      detail::to_text(reserve_kept()) + " s reserve)"
                                                                : std::string());
        finished_ = true;
        return;
    }
    route_ = route.nodes;
    report_.first_route = route.nodes;
    if (route_.size() == 1) finish(MissionStatus::Completed, "");
}

Route MissionSupervisor::plan_from(int node, double time_left, bool may_spend_margins) {
    RouteRequest request;
    request.start = node;
    request.target = target_;  // validated by the planner
    request.removed_edges = removed_;
    request.collected = report_.visited;
    request.collected.insert(request.collected.end(), claimed_.begin(), claimed_.end());
    double compute = 0.0;
    auto attempt = [&](double budget, double factor) {
        request.budget = std::max(0.0, budget);
        request.edge_times = edge_times_ * factor;
        Route route = route_planner_.plan(graph_, request);
        compute += route.wall_time;
        return route;
    };
    if (options_.policy == ReroutePolicy::Robust) {
        // The robust policy may also rule out first legs that leave no way home.
        auto attempt_without = [&](double budget, double factor, const std::vector<int>& first_legs) {
            request.removed_edges = removed_;
            request.removed_edges.insert(request.removed_edges.end(), first_legs.begin(), first_legs.end());
            Route route = attempt(budget, factor);
            request.removed_edges = removed_;
            return route;
        };
        Route route = plan_robust(node, time_left, may_spend_margins, attempt_without);
        report_.route_compute_time += compute;
        route.wall_time = compute;
        last_budget_ = request.budget;
        return route;
    }
    Route route = attempt(time_left - reserve_kept(), forecast_factor());
    // The margins are there to be spent when nothing fits with them kept: first the reserve,
    // then the learnt forecast factor (the forecast's own times). Never more than time_left.
    if (route.status != RouteStatus::Feasible && may_spend_margins && reserve_kept() > 0.0) {
        route = attempt(time_left, forecast_factor());
        reserve_spent_ = true;
        margin_note_ = "nothing fits with the reserve kept back: the reserve is spent";
    }
    if (route.status != RouteStatus::Feasible && may_spend_margins && forecast_factor() > 1.0) {
        route = attempt(time_left, 1.0);
        reserve_spent_ = factor_spent_ = true;
        margin_note_ = "nothing fits with the reserve or the forecast margin: both are spent";
    }
    report_.route_compute_time += compute;
    route.wall_time = compute;
    last_budget_ = request.budget;
    return route;
}

Route MissionSupervisor::plan_robust(int node, double time_left, bool may_spend_margins,
                                     const std::function<Route(double, double, const std::vector<int>&)>& attempt) {
    // Routes are planned to fill the time left at the learnt mean error; what keeps the vehicle
    // safe is the way home: the first leg, then the most robust path home from its head, must fit
    // at the pessimistic quantile. A route whose first leg fails it is planned again with that
    // first leg ruled out; when no first leg passes, the fastest way home from here is taken.
    // A route that fills the time at the mean would fail that test near its end and be cut short
    // there, where little is left to choose from: the route's budget is lowered by what its own
    // tests, flown at the mean, would lack (route_deficit), so the margin the end needs is planned
    // for while the route can still be chosen around it.
    constexpr int kShrinks = 3;
    const double mean = robust_mean_factor();
    robust_factor_ = mean;
    std::vector<int> ruled_out;  // first legs that leave no way home
    Route route, passed;
    bool has_passed = false;
    double budget = time_left, best_merit = 0.0;
    int shrinks = 0;
    for (std::size_t round = 0; round <= graph_.neighbors(node).size() + kShrinks; ++round) {
        route = attempt(budget, mean, ruled_out);
        if (route.status != RouteStatus::Feasible) break;
        if (route.nodes.size() >= 2 && !way_home_fits(node, route.nodes[1], time_left)) {
            ruled_out.push_back(graph_.edge_index(node, route.nodes[1]));
            continue;
        }
        // A lower budget can drop a whole loop where the deficit was a minute: of the routes
        // found, the one that fills the most at the mean, each second its tests would lack
        // counted twice (the route itself is safe: every leg is tested again before it is flown).
        const double deficit = route_deficit(route.nodes, time_left, mean);
        const double merit = rest_time(route.nodes, 0) * mean - 2.0 * std::max(0.0, deficit);
        if (!has_passed || merit > best_merit) {
            passed = route;
            best_merit = merit;
        }
        has_passed = true;
        if (deficit <= 0.0 || shrinks == kShrinks) break;
        budget -= deficit;
        ++shrinks;
    }
    if (has_passed) {
        planned_slack_ = time_left - rest_time(passed.nodes, 0) * mean;
        return passed;
    }
    // The fastest way home from here, at the learnt mean error (else at the forecast's times).
    // At the start it must fit at the quantile: nothing is lost by not setting out.
    for (const double factor : {mean, 1.0}) {
        robust_factor_ = factor;
        Route home = attempt(time_left, factor, {});
        if (home.status != RouteStatus::Feasible) {
            route = home;
            continue;
        }
        home = attempt(home.shortest_time, factor, {});
        if (!may_spend_margins && home.nodes.size() >= 2 && !way_home_fits(node, home.nodes[1], time_left)) {
            home.status = RouteStatus::Infeasible;
            home.message = "the fastest path home does not fit the battery at the robust policy's pessimistic "
                           "quantile (robust_sigmas, bias_prior_sd and leg_error_sd set it)";
            return home;
        }
        if (may_spend_margins)
            margin_note_ = "no route keeps a way home at the pessimistic quantile: the fastest way home at " +
                           std::string(factor == 1.0 ? "the forecast's times" : "the learnt mean error");
        return home;
    }
    return route;
}

void MissionSupervisor::read_members(const std::vector<const CurrentField*>& members) {
    // What each member says of each edge's time, as log(member's time / the planning field's).
    // t_ij becomes the planning field's time times exp(the members' mean): where the members agree
    // that the forecast is off, their consensus; their spread about it is the leg's uncertainty.
    // A member that cannot fly a direction the forecast can leaves that direction no way home.
    if (members.size() < 2)
        detail::fail_argument("forecast_members", static_cast<double>(members.size()),
                              "members; the robust policy needs at least 2 (their spread is the forecast's "
                              "uncertainty), or none");
    for (std::size_t k = 0; k < members.size(); ++k) {
        if (members[k] == nullptr)
            detail::fail_argument("forecast_members", static_cast<double>(k), "is null (the index of the member)");
        require_data_times(*members[k], report_.battery_time, "forecast_members");
        const Eigen::MatrixX2d t = expected_edge_times(graph_, vehicle_, options_.edge_cost_model, members[k]);
        member_log_ratios_.push_back((t.array() / edge_times_.array()).log().matrix());
    }
    for (Eigen::Index e = 0; e < edge_times_.rows(); ++e)
        for (int d = 0; d < 2; ++d) {
            if (!std::isfinite(edge_times_(e, d))) continue;
            double sum = 0.0;
            int finite = 0;
            for (const Eigen::MatrixX2d& r : member_log_ratios_)
                if (std::isfinite(r(e, d))) {
                    sum += r(e, d);
                    ++finite;
                }
            member_mean_(e, d) = finite > 0 ? sum / finite : 0.0;
            for (Eigen::MatrixX2d& r : member_log_ratios_) r(e, d) -= member_mean_(e, d);
        }
    edge_times_ = (edge_times_.array() * member_mean_.array().exp()).matrix();
    // The members' spread is itself estimated from a few members: the way home's quantile is the
    // predictive one (Student's t), robust_sigmas its normal-theory confidence.
    if (options_.robust_sigmas > 0.0)
        member_widening_ = detail::predictive_widening(options_.robust_sigmas, static_cast<int>(members.size()));
}

double MissionSupervisor::leg_path_time(int from, int to) const {
    // The vehicle flies local paths, not straight legs, and in a current the two differ by a few
    // per cent either way: the way home is judged on the paths that would be flown. Planned in
    // the planning field when first looked at (leaving now), then cached: a leg's path is the same
    // whatever the seed (the reference path seeds the search), in a steady field whatever the time.
    const auto key = std::make_pair(from, to);
    const auto found = leg_path_times_.find(key);
    if (found != leg_path_times_.end()) return found->second;
    LocalPathOptions o = options_.path;
    o.problem.cost.start_time = clock_;
    const LocalPath path = plan_leg(from, to, o);
    leg_path_compute_ += path.wall_time;
    const auto [e, d] = directed_edge(from, to);
    const double straight = edge_times_(e, d) / std::exp(member_mean_(e, d));
    // No path at all (it would end after the battery, plan_leg): no way home through this leg. A
    // path that breaks a limit is still the one flown (short legs: often twice the straight
    // leg's length), so its time counts, not the straight leg's.
    const double t = path.points.rows() < 2 ? std::numeric_limits<double>::infinity()
                     : flown_path_time(path) > 0.0 ? flown_path_time(path)
                                                   : straight;
    leg_path_times_.emplace(key, t);
    return t;
}

double MissionSupervisor::flown_path_time(const LocalPath& path) {
    const bool flown = path.status == LocalPathStatus::Feasible || path.status == LocalPathStatus::LimitsViolated;
    return flown && std::isfinite(path.travel_time) && path.travel_time > 0.0 ? path.travel_time : 0.0;
}

double MissionSupervisor::leg_error_variance(int from, int to) const {
    const double t = raw_leg_time(from, to);
    const double seconds = t > 0.0 ? std::pow(options_.unresolved_seconds / t, 2) : 0.0;
    if (member_log_ratios_.empty()) return options_.leg_error_sd * options_.leg_error_sd + seconds;
    const auto [e, d] = directed_edge(from, to);
    double sum2 = 0.0;
    for (const Eigen::MatrixX2d& r : member_log_ratios_) sum2 += r(e, d) * r(e, d);
    const double members = sum2 / static_cast<double>(member_log_ratios_.size() - 1);
    return members + options_.unresolved_sd * options_.unresolved_sd + seconds;  // inf when a member cannot fly it
}

double MissionSupervisor::path_quantile(const std::vector<int>& nodes) const {
    // log(flown / planned) = bias + the members' error + the unresolved error. The members' error
    // of a path is each member's time of the whole path against their mean (so a member slow on one
    // leg and fast on the next is not counted twice, and one slow on every leg is); the
    // unresolved part (or, without members, the whole error) is independent from leg to leg. All
    // of it is then conditioned on the flown legs' errors (conditioning()), the variance never
    // below kFloor of what it was before. The members' variance is widened by the Student-t
    // factor (read_members): what a few members' scatter leaves unknown, no leg flown tells.
    constexpr double kFloor = 0.25;
    const std::size_t legs = nodes.size() < 2 ? 0 : nodes.size() - 1;
    if (legs == 0) return 0.0;
    std::vector<double> times(legs);
    std::vector<std::pair<int, int>> dirs(legs);
    double mean_time = 0.0, independent = 0.0;
    const double unresolved2 = member_log_ratios_.empty() ? options_.leg_error_sd * options_.leg_error_sd
                                                          : options_.unresolved_sd * options_.unresolved_sd;
    for (std::size_t k = 0; k < legs; ++k) {
        const auto [e, d] = directed_edge(nodes[k], nodes[k + 1]);
        dirs[k] = {e, d};
        times[k] = leg_path_time(nodes[k], nodes[k + 1]) * std::exp(member_mean_(e, d));
        mean_time += times[k];
        independent += times[k] * times[k] * unresolved2 + options_.unresolved_seconds * options_.unresolved_seconds;
    }
    if (!std::isfinite(mean_time)) return std::numeric_limits<double>::infinity();
    const auto n = static_cast<Eigen::Index>(member_log_ratios_.size());
    Eigen::VectorXd logs(n);
    for (Eigen::Index m = 0; m < n; ++m) {
        const Eigen::MatrixX2d& r = member_log_ratios_[static_cast<std::size_t>(m)];
        double x = 0.0;
        for (std::size_t k = 0; k < legs; ++k) x += times[k] * std::exp(r(dirs[k].first, dirs[k].second));
        if (!std::isfinite(x)) return std::numeric_limits<double>::infinity();
        logs(m) = std::log(x / mean_time);
    }
    const double member_mean = n > 0 ? logs.mean() : 0.0;
    logs.array() -= member_mean;
    const double member_variance = n > 1 ? logs.squaredNorm() / static_cast<double>(n - 1) : 0.0;
    const Conditioning& c = conditioning();
    const double b2 = options_.bias_prior_sd * options_.bias_prior_sd;
    const double widening2 = member_widening_ * member_widening_;
    double mean = member_mean,
           variance = c.spread * (widening2 * member_variance + independent / (mean_time * mean_time)) + b2;
    if (c.legs > 0) {
        Eigen::VectorXd covariance = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(c.legs), b2);
        if (n > 1) covariance += c.spread * (c.members.transpose() * logs) / static_cast<double>(n - 1);
        mean += covariance.dot(c.weights);
        variance = std::max(variance - covariance.dot(c.covariance.solve(covariance)), kFloor * variance);
    }
    return mean_time * std::exp(mean + options_.robust_sigmas * std::sqrt(variance));
}

bool MissionSupervisor::way_home_fits(int from, int next, double time_left) const {
    return way_home_time(from, next, {}) <= time_left * (1 + 1e-9);
}

double MissionSupervisor::route_deficit(const std::vector<int>& route, double time_left, double mean) const {
    // At each node of the route after the first, flown at the learnt mean: how much the next
    // leg's way home at the quantile exceeds the time that would be left there.
    double flown = 0.0, worst = 0.0;
    std::vector<int> passed;
    for (std::size_t k = 1; k + 1 < route.size(); ++k) {
        flown += raw_leg_time(route[k - 1], route[k]) * mean;
        passed.push_back(graph_.edge_index(route[k - 1], route[k]));
        worst = std::max(worst, way_home_time(route[k], route[k + 1], passed) - (time_left - flown));
    }
    return worst;
}

double MissionSupervisor::way_home_time(int from, int next, const std::vector<int>& also_flown) const {
    // The leg from -> next, then the most robust path home from next on edges not flown (nor this
    // leg's): the shortest at each edge's own pessimistic time, judged as a whole at the quantile.
    std::vector<char> blocked(static_cast<std::size_t>(graph_.n_edges()), 0);
    for (int e : removed_) blocked[static_cast<std::size_t>(e)] = 1;
    for (int e : also_flown) blocked[static_cast<std::size_t>(e)] = 1;
    const int leg_edge = graph_.edge_index(from, next);
    if (leg_edge >= 0) blocked[static_cast<std::size_t>(leg_edge)] = 1;
    const ErrorModel m = error_model();
    const double z = options_.robust_sigmas;
    std::vector<int> path = {from};
    if (next != target_) {
        const std::vector<int> home = graph_.shortest_path(next, target_, [&](int a, int b) {
            if (blocked[static_cast<std::size_t>(graph_.edge_index(a, b))]) return std::numeric_limits<double>::infinity();
            return raw_leg_time(a, b) * std::exp(z * std::sqrt(m.spread * leg_error_variance(a, b)));
        });
        if (home.empty()) return std::numeric_limits<double>::infinity();
        path.insert(path.end(), home.begin(), home.end());
    } else {
        path.push_back(next);
    }
    return path_quantile(path);
}

const MissionSupervisor::Conditioning& MissionSupervisor::conditioning() const {
    // Each flown leg says log(flown / planned) - the members' mean = bias + the members' error +
    // the unresolved error. Taken together as one Gaussian (the bias shared by every leg, the
    // members' error with the members' covariance, the unresolved part independent), the flown
    // legs' errors predict the rest: a leg near those that came in slow is likely slow too, as
    // far as the members say the two go together. The members' covariance is shrunk towards its
    // diagonal (kRidge): a few dozen members' chance correlations between legs would otherwise make the
    // prediction over-confident (measured on 140 missions: the truth's error in units of the
    // conditioned sd has sd 1.0, and the sd falls by a quarter). The flown leg's unresolved part
    // counts twice: its own, and its local path against the straight leg the members timed.
    //
    // The spread factor on the error variance is the legs' mean squared error in units of each
    // leg's variance, with ten legs' worth of prior at 1; a leg's share is capped at kClip^2, so
    // that one leg through a feature the forecast misplaced (they happen, at 6 sd and more) does
    // not make the rest of the mission four times as cautious.
    constexpr double kPriorLegs = 10.0, kClip = 3.0, kRidge = 0.5;
    Conditioning& c = conditioning_;
    if (c.legs == flown_errors_.size()) return c;
    c.legs = flown_errors_.size();
    const Eigen::Index k = static_cast<Eigen::Index>(c.legs);
    const double b2 = options_.bias_prior_sd * options_.bias_prior_sd;
    double precision_sum = 0.0, weighted = 0.0;
    for (const FlownError& f : flown_errors_) {
        precision_sum += 1.0 / f.variance;
        weighted += f.error / f.variance;
    }
    c.spread = 1.0;
    if (c.legs >= 2) {
        const double centre = weighted / precision_sum;
        double squares = 0.0;
        for (const FlownError& f : flown_errors_)
            squares += std::min(kClip * kClip, (f.error - centre) * (f.error - centre) / f.variance);
        c.spread = (kPriorLegs + squares) / (kPriorLegs + static_cast<double>(k) - 1.0);
    }
    c.bias_mean = 0.0;
    c.bias_variance = b2;
    if (k == 0) return c;
    const auto n = static_cast<Eigen::Index>(member_log_ratios_.size());
    Eigen::MatrixXd covariance = Eigen::MatrixXd::Constant(k, k, b2);
    if (n > 0) {
        c.members.resize(n, k);
        for (Eigen::Index i = 0; i < k; ++i) c.members.col(i) = flown_errors_[static_cast<std::size_t>(i)].members;
        Eigen::MatrixXd members = c.members.transpose() * c.members / static_cast<double>(n - 1);
        members.diagonal() *= 1.0 + kRidge;
        covariance += c.spread * members;
    }
    const double unresolved = n > 0 ? 4.0 * options_.unresolved_sd * options_.unresolved_sd
                                    : options_.leg_error_sd * options_.leg_error_sd;
    covariance.diagonal().array() += c.spread * unresolved + 1e-12;
    for (Eigen::Index i = 0; i < k; ++i) covariance(i, i) += c.spread * flown_errors_[static_cast<std::size_t>(i)].seconds;
    c.covariance.compute(covariance);
    Eigen::VectorXd errors(k);
    for (Eigen::Index i = 0; i < k; ++i) errors(i) = flown_errors_[static_cast<std::size_t>(i)].error;
    c.weights = c.covariance.solve(errors);
    const Eigen::VectorXd ones = Eigen::VectorXd::Ones(k);
    c.bias_mean = b2 * ones.dot(c.weights);
    c.bias_variance = std::max(0.0, b2 - b2 * b2 * ones.dot(c.covariance.solve(ones)));
    return c;
}

MissionSupervisor::ErrorModel MissionSupervisor::error_model() const {
    const Conditioning& c = conditioning();
    return {c.bias_mean, c.bias_variance, c.spread};
}

double MissionSupervisor::robust_mean_factor() const { return std::exp(error_model().mean); }

double MissionSupervisor::rest_time(const std::vector<int>& route, std::size_t from) const {
    double total = 0.0;
    for (std::size_t k = from; k + 1 < route.size(); ++k) total += raw_leg_time(route[k], route[k + 1]);
    return total;
}

double MissionSupervisor::raw_leg_time(int from, int to) const {
    const auto [e, d] = directed_edge(from, to);
    return edge_times_(e, d);
}

std::pair<int, int> MissionSupervisor::directed_edge(int from, int to) const {
    const int e = graph_.edge_index(from, to);
    return {e, graph_.edges()(e, 0) == from ? 0 : 1};
}

bool MissionSupervisor::done() const { return finished_; }

double MissionSupervisor::remaining() const {
    return report_.battery_time - clock_ -
           (options_.charge_compute_time ? report_.route_compute_time + report_.path_compute_time + leg_path_compute_
                                         : 0.0);
}

double MissionSupervisor::reserve_kept() const {
    return options_.policy == ReroutePolicy::Reserve && !reserve_spent_ ? options_.reserve : 0.0;
}

double MissionSupervisor::forecast_factor() const {
    if (options_.policy == ReroutePolicy::Robust) return robust_factor_;
    if (options_.policy != ReroutePolicy::Reserve || factor_spent_) return 1.0;
    // The legs flown so far tell how optimistic the forecast is along the paths actually planned.
    const double bias =
        options_.learn_forecast_error && flown_planned_ > 0.0 ? std::max(1.0, flown_measured_ / flown_planned_) : 1.0;
    return bias * (1.0 + options_.forecast_margin);
}

double MissionSupervisor::leg_expected_time(int from, int to) const { return raw_leg_time(from, to) * forecast_factor(); }

void MissionSupervisor::finish(MissionStatus status, const std::string& message) {
    report_.status = status;
    report_.message = message;
    finished_ = true;
    // A leg flown on a path that breaks the vehicle's limits (a dive steeper than pitch_max, a turn
    // tighter than yaw_rate_max) was flown faster than the vehicle can: say so, once, in the report.
    int broken = 0;
    const LegRecord* first = nullptr;
    for (const LegRecord& leg : report_.legs)
        if (leg.path_status == LocalPathStatus::LimitsViolated && broken++ == 0) first = &leg;
    if (first != nullptr)
        report_.warnings.push_back(std::to_string(broken) + " of " + std::to_string(report_.legs.size()) +
                                   " legs were flown on paths that break the vehicle's limits (their path_status "
                                   "is 'limits_violated'; their times are shorter than the vehicle can fly); the "
                                   "first, " + std::to_string(first->from) + " -> " + std::to_string(first->to));
}

LocalPath MissionSupervisor::plan_leg(int from, int to, const LocalPathOptions& options) const {
    try {
        return LocalPathPlanner(options).plan(graph_.position(from), graph_.position(to), field_, vehicle_);
    } catch (const DataTimesError& e) {
        // The data cover the whole battery (require_data_times): a leg whose best path runs past
        // their times ends after the battery does, an ordinary outcome (the battery runs out on
        // it, or the way home does not fit), not an error.
        LocalPath path;
        path.status = LocalPathStatus::Unreachable;
        path.travel_time = std::numeric_limits<double>::infinity();
        path.message = std::string("it would end after the battery: ") + e.what();
        return path;
    }
}

const LocalPath& MissionSupervisor::plan_next_leg() {
    if (finished_) throw Error("MissionSupervisor::plan_next_leg: the mission is over (" + to_string(report_.status) + ")");
    const int from = route_[next_], to = route_[next_ + 1];
    LocalPathOptions o = options_.path;
    o.problem.cost.start_time = clock_;
    o.settings.set_seed(o.settings.foa.seed + report_.legs.size());  // each leg its own stream, reproducibly
    next_path_ = plan_leg(from, to, o);
    report_.path_compute_time += next_path_.wall_time;
    if (flown_path_time(next_path_) > 0.0) leg_path_times_[{from, to}] = next_path_.travel_time;
    has_path_ = true;
    return next_path_;
}

void MissionSupervisor::report_leg(double measured_time) {
    if (finished_) throw Error("MissionSupervisor::report_leg: the mission is over (" + to_string(report_.status) + ")");
    if (!has_path_) throw Error("MissionSupervisor::report_leg: plan_next_leg() first");
    if (std::isnan(measured_time) || measured_time < 0.0)
        detail::fail_argument("measured_time", measured_time, "must be non-negative (inf: the leg could not be flown)");
    const int from = route_[next_], to = route_[next_ + 1];
    LegRecord leg;
    leg.from = from;
    leg.to = to;
    leg.expected_time = leg_expected_time(from, to);
    leg.actual_time = measured_time;
    leg.planned_time = next_path_.travel_time;
    leg.start_time = clock_;
    leg.compute_time = next_path_.wall_time;
    leg.path_status = next_path_.status;
    leg.path = next_path_.points;
    report_.legs.push_back(std::move(leg));
    has_path_ = false;
    note_past_data(clock_, clock_ + measured_time, from, to);
    clock_ += measured_time;
    removed_.push_back(graph_.edge_index(from, to));
    current_ = to;
    ++next_;
    report_.visited.push_back(to);

    if (remaining() < 0.0) {
        finish(MissionStatus::BatteryExhausted, std::isfinite(measured_time)
                                                    ? "the battery ran out on the leg " + std::to_string(from) + " -> " +
                                                          std::to_string(to)
                                                    : "the leg " + std::to_string(from) + " -> " + std::to_string(to) +
                                                          " could not be flown: " +
                                                          (next_path_.message.empty() ? "the current beats the vehicle"
                                                                                      : next_path_.message));
        return;
    }
    if (current_ == target_ && next_ + 1 == route_.size()) {
        finish(MissionStatus::Completed, "");
        return;
    }
    const double expected = report_.legs.back().expected_time;
    const double planned = report_.legs.back().planned_time;
    if (std::isfinite(planned) && planned > 0.0 && std::isfinite(measured_time)) {
        flown_planned_ += planned;
        flown_measured_ += measured_time;
    }
    if (options_.policy == ReroutePolicy::Robust) {
        // What the leg says of the error: its flown time against the path's time in the planning
        // field (the local path's own gain or loss on the straight leg is no forecast error).
        const auto [e, d] = directed_edge(from, to);
        const double mean = member_mean_(e, d);
        const double variance = leg_error_variance(from, to);
        const double planned_time = std::isfinite(planned) && planned > 0.0 ? planned : raw_leg_time(from, to) / std::exp(mean);
        if (planned_time > 0.0 && measured_time > 0.0 && std::isfinite(planned_time) && std::isfinite(variance)) {
            FlownError f;
            f.variance = variance;
            f.seconds = std::pow(options_.unresolved_seconds / planned_time, 2);
            f.error = std::log(measured_time / planned_time) - mean;
            f.members.resize(static_cast<Eigen::Index>(member_log_ratios_.size()));
            for (std::size_t m = 0; m < member_log_ratios_.size(); ++m)
                f.members(static_cast<Eigen::Index>(m)) = member_log_ratios_[m](e, d);
            flown_errors_.push_back(std::move(f));
        }
        // Late: the rest no longer fits at the learnt mean; unsafe: the next leg leaves no way home
        // at the quantile; moved: the rest at the mean leaves robust_slack seconds more or less
        // than the route was planned to leave.
        const double needed = rest_time(route_, next_) * robust_mean_factor();
        if (needed > remaining())
            replan("the rest of the route (" + detail::to_text(needed) + " s at the learnt mean error) no longer "
                   "fits the remaining " + detail::to_text(remaining()) + " s");
        else if (next_ + 1 < route_.size() && !way_home_fits(current_, route_[next_ + 1], remaining()))
            replan("after the leg to " + std::to_string(route_[next_ + 1]) + " the way home would not fit the "
                   "remaining " + detail::to_text(remaining()) + " s at the pessimistic quantile");
        else if (std::abs(remaining() - needed - planned_slack_) >= options_.robust_slack && options_.robust_slack > 0.0)
            replan("the rest of the route (" + detail::to_text(needed) + " s at the learnt mean error) leaves " +
                   detail::to_text(remaining() - needed) + " s of the remaining " + detail::to_text(remaining()) +
                   " s, planned to leave " + detail::to_text(planned_slack_) + " s: " +
                   (remaining() - needed > planned_slack_ ? "time to buy more nodes" : "time to plan the end again"));
        return;
    }
    if (options_.policy == ReroutePolicy::Paper) {
        if (measured_time > expected + options_.reroute_tolerance)
            replan("the leg " + std::to_string(from) + " -> " + std::to_string(to) + " took " +
                   detail::to_text(measured_time) + " s, expected " + detail::to_text(expected) + " s");
        return;
    }
    // Reserve policy: the rest of the route must fit what is left minus the reserve.
    double rest = 0.0;
    for (std::size_t k = next_; k + 1 < route_.size(); ++k) rest += leg_expected_time(route_[k], route_[k + 1]);
    early_ += expected - measured_time;
    if (rest > remaining() - reserve_kept())
        replan("the rest of the route (" + detail::to_text(rest) + " s) no longer fits the remaining " +
               detail::to_text(remaining()) + " s less the " + detail::to_text(reserve_kept()) + " s reserve");
    else if (early_ >= options_.early_gain && early_ > 0.0)
        replan("legs came in " + detail::to_text(early_) + " s early: time to buy more nodes");
}

void MissionSupervisor::require_data_times(const CurrentField& field, double battery_time, const char* which) {
    // Under OutOfDomain::Error a mission that may run past the data is refused before it
    // starts, not half-way through a leg.
    if (field.policy() != OutOfDomain::Error) return;
    if (0.0 < field.time_begin() || battery_time > field.time_end())
        throw DomainError(std::string(which) + ": the mission runs from t = 0 to t = " + detail::to_text(battery_time) +
                          " s (the battery time) but the current data cover t in [" +
                          detail::to_text(field.time_begin()) + ", " + detail::to_text(field.time_end()) +
                          "] s; shorten the battery, move the data's time origin, or read the data with "
                          "out_of_domain = 'clamp' (the nearest snapshot is then used, and the report says so)");
}

void MissionSupervisor::note_past_data(double leg_start, double leg_end, int from, int to) {
    const double end = field_.time_end();
    if (past_data_noted_ || field_.policy() == OutOfDomain::Error || !(leg_end > end)) return;
    past_data_noted_ = true;
    report_.warnings.push_back("the current data end at t = " + detail::to_text(end) + " s; from t = " +
                               detail::to_text(std::max(leg_start, end)) + " s (the leg " + std::to_string(from) +
                               " -> " + std::to_string(to) + ") the mission was planned in the field's " +
                               (field_.policy() == OutOfDomain::Zero ? "still water (out_of_domain = 'zero')"
                                                                     : "last snapshot (out_of_domain = 'clamp')"));
}

void MissionSupervisor::replan(const std::string& reason) {
    const Route route = plan_from(current_, remaining());
    RerouteRecord record;
    record.at_node = current_;
    record.reason = reason;
    if (!margin_note_.empty()) record.reason += "; " + margin_note_;
    margin_note_.clear();
    record.old_route.assign(route_.begin() + static_cast<std::ptrdiff_t>(next_), route_.end());
    record.remaining_time = last_budget_;
    record.compute_time = route.wall_time;
    early_ = 0.0;
    if (route.status != RouteStatus::Feasible) {
        record.new_route.clear();
        report_.reroutes.push_back(std::move(record));
        finish(MissionStatus::BatteryExhausted, "no route to the target fits the remaining time: " + route.message);
        return;
    }
    record.new_route = route.nodes;
    report_.reroutes.push_back(std::move(record));
    route_ = route.nodes;
    next_ = 0;
    if (route_.size() == 1) finish(MissionStatus::Completed, "");  // re-planned at the target
}

std::vector<int> MissionSupervisor::route_ahead() const {
    if (finished_ || route_.empty()) return {current_};
    return std::vector<int>(route_.begin() + static_cast<std::ptrdiff_t>(next_), route_.end());
}

RouteRequest MissionSupervisor::replan_request() const {
    RouteRequest request;
    request.start = current_;
    request.target = target_;
    request.removed_edges = removed_;
    request.collected = report_.visited;
    request.collected.insert(request.collected.end(), claimed_.begin(), claimed_.end());
    const bool robust = options_.policy == ReroutePolicy::Robust;
    request.budget = std::max(0.0, remaining() - reserve_kept());
    request.edge_times = edge_times_ * (robust ? robust_mean_factor() : forecast_factor());
    return request;
}

bool MissionSupervisor::follow(const std::vector<int>& route, const std::string& reason) {
    if (finished_ || has_path_) return false;
    const RouteRequest request = replan_request();
    if (!check_route(graph_, request, route).empty()) return false;
    if (options_.policy == ReroutePolicy::Robust && route.size() >= 2 && !way_home_fits(current_, route[1], remaining()))
        return false;
    RerouteRecord record;
    record.at_node = current_;
    record.reason = reason;
    record.old_route = route_ahead();
    record.new_route = route;
    record.remaining_time = request.budget;
    report_.reroutes.push_back(std::move(record));
    if (report_.legs.empty()) report_.first_route = route;
    if (options_.policy == ReroutePolicy::Robust) robust_factor_ = robust_mean_factor();
    route_ = route;
    next_ = 0;
    early_ = 0.0;
    if (route_.size() == 1) finish(MissionStatus::Completed, "");
    return true;
}

void MissionSupervisor::reroute(const std::string& reason) {
    if (finished_) throw Error("MissionSupervisor::reroute: the mission is over (" + to_string(report_.status) + ")");
    if (has_path_) throw Error("MissionSupervisor::reroute: between legs only (the next leg is planned)");
    replan(reason);
}

void MissionSupervisor::abort(const std::string& reason) {
    if (finished_) return;
    finished_ = true;
    has_path_ = false;
    report_.status = MissionStatus::Aborted;
    report_.message = reason;
}

MissionReport MissionSupervisor::report() const {
    MissionReport r = report_;
    r.route_time = clock_;
    r.remaining_time = remaining();
    r.path_compute_time += leg_path_compute_;  // the local paths the way home was judged on
    r.compute_time = r.route_compute_time + r.path_compute_time;
    r.mission_cost = route_time_fit_cost(clock_, r.battery_time) + r.compute_time;
    std::set<int> distinct(r.visited.begin(), r.visited.end());
    r.score = 0.0;
    for (int v : distinct) r.score += graph_.scores()(v);
    return r;
}

MissionReport MissionSupervisor::run(const CurrentField& truth) {
    require_data_times(truth, report_.battery_time, "truth");
    while (!done()) {
        const LocalPath& path = plan_next_leg();
        if (path.points.rows() < 2) {  // no path to fly (it would end after the battery)
            report_leg(std::numeric_limits<double>::infinity());
            continue;
        }
        PathCostOptions flown = options_.path.problem.cost;
        flown.start_time = clock_;
        report_leg(evaluate_path(path.points, truth, vehicle_, flown).travel_time);
    }
    return report();
}

}  // namespace auvplan
