#include "cmgp/render/HtmlRenderer.h"

#include <nlohmann/json.hpp>
#include <sstream>

#include "cmgp/io/PlanWriter.h"
#include "internal/SvgScene.h"

namespace cmgp {

namespace {

using json = nlohmann::ordered_json;

// Playback rate at speed 1 [steps/s].
constexpr double kStepsPerSecond = 10.0;
// The speeds offered by the speed control; kDefaultSpeed is selected.
constexpr double kSpeeds[] = {0.25, 0.5, 1.0, 2.0, 4.0, 8.0};
constexpr double kDefaultSpeed = 1.0;

json vectorJson(const Vector2& v) { return json::array({v.x(), v.y()}); }
json poseJson(const Pose2& X) { return json::array({X.x(), X.y(), X.theta}); }

json viewerData(const Problem& problem, const Plan* plan, const internal::SvgScene& scene) {
    const internal::DrawingSizes& sizes = scene.sizes();
    json outline = json::array();
    for (const Vector2& v : problem.objectOutline.vertices()) outline.push_back(vectorJson(v));
    json colors = {{"finger", internal::kFingerColor},      {"new_finger", internal::kNewFingerColor},
                   {"env_force", internal::kEnvForceColor}, {"finger_force", internal::kFingerForceColor},
                   {"normal", internal::kNormalColor},      {"pose", internal::kPoseColor},
                   {"pose_fill", internal::kPoseFill},      {"path", internal::kPathColor},
                   {"violation", internal::kViolationColor}};
    for (const ContactState mode : internal::legendModes()) colors[contactStateName(mode)] = internal::modeColor(mode);

    json data = {{"format", "cmgp-viewer/1"},
                 {"problem",
                  {{"name", problem.name},
                   {"outline", outline},
                   {"finger_radius", problem.fingerRadius},
                   {"weight", problem.weight()},
                   {"start", poseJson(problem.start)},
                   {"goal", poseJson(problem.goal.pose)}}},
                 {"style",
                  {{"force_scale", sizes.forceScale},
                   {"min_force", sizes.minForce},
                   {"normal_length", sizes.normalLength},
                   {"orientation_length", sizes.orientationLength},
                   {"contact_radius", sizes.contactRadius},
                   {"finger_radius", sizes.fingerRadius},
                   {"arrow_half_width", sizes.arrowHalfWidth},
                   {"key_stroke", sizes.keyStroke},
                   {"thin_stroke", sizes.thinStroke},
                   {"decimals", sizes.decimals},
                   {"colors", colors}}},
                 {"playback", {{"steps_per_second", kStepsPerSecond}}},
                 {"plan", nullptr}};
    if (plan == nullptr || plan->steps.empty()) return data;

    data["plan"] = json::parse(planToJson(*plan));  // the cmgp-plan/1 document, as written by cmgp plan
    json fingerNormals = json::array();
    json newFingers = json::array();
    json contactObstacles = json::array();
    for (std::size_t k = 0; k < plan->steps.size(); ++k) {
        json obstacles = json::array();
        for (std::size_t j = 0; j < plan->steps[k].envContacts.size(); ++j) {
            obstacles.push_back(scene.contactObstacle(k, j));
        }
        contactObstacles.push_back(obstacles);
        json normals = json::array();
        for (const auto& p : plan->steps[k].fingers) {
            normals.push_back(p ? vectorJson(scene.outlineNormal(*p)) : json(nullptr));
        }
        fingerNormals.push_back(normals);
        json changed = json::array();
        for (const bool c : scene.newFingers(k)) changed.push_back(c);
        newFingers.push_back(changed);
    }
    data["derived"] = {{"key_steps", scene.keySteps()},
                       {"finger_normals", fingerNormals},
                       {"new_fingers", newFingers},
                       {"contact_obstacles", contactObstacles}};
    return data;
}

// JSON safe inside <script>: every '<', '>' and '&' (which occur only inside strings) escaped.
std::string scriptSafeJson(const json& data) {
    const std::string text = data.dump();
    std::string result;
    result.reserve(text.size());
    for (const char c : text) {
        if (c == '<') {
            result += "\\u003c";
        } else if (c == '>') {
            result += "\\u003e";
        } else if (c == '&') {
            result += "\\u0026";
        } else {
            result += c;
        }
    }
    return result;
}

std::string speedLabel(double speed) {
    std::ostringstream text;
    text << speed;
    return text.str();
}

constexpr const char* kStyleSheet = R"CSS(
html, body { margin: 0; height: 100%; }
body { display: flex; background: #f4f4f2; color: #222; font: 14px/1.4 sans-serif; }
#view { flex: 1 1 auto; min-width: 0; background: #ffffff; }
#view svg { display: block; width: 100%; height: 100vh; }
#side { flex: 0 0 360px; height: 100vh; overflow-y: auto; box-sizing: border-box; padding: 12px 16px;
        border-left: 1px solid #d8d8d8; }
h1 { font-size: 17px; margin: 0 0 2px; word-break: break-word; }
h2 { font-size: 13px; margin: 10px 0 4px; color: #555; text-transform: uppercase; letter-spacing: 0.04em; }
.subtitle { color: #666; margin: 0 0 10px; }
.buttons { display: flex; gap: 6px; }
.buttons button { font-size: 14px; min-width: 56px; padding: 4px 10px; cursor: pointer; }
#slider { width: 100%; margin: 10px 0 6px; }
.options { display: flex; flex-wrap: wrap; gap: 4px 14px; font-size: 13px; }
#panel { background: #ffffff; border: 1px solid #d8d8d8; border-radius: 4px; padding: 8px 10px; margin: 12px 0; }
#panel .row { margin: 2px 0; }
#panel .label { color: #666; display: inline-block; min-width: 52px; }
#node-flag { margin-left: 8px; padding: 0 6px; border-radius: 3px; background: #222222; color: #ffffff;
             font-size: 11px; }
#node-flag:empty { display: none; }
table { border-collapse: collapse; width: 100%; font-size: 12px; font-variant-numeric: tabular-nums; }
th, td { text-align: left; padding: 2px 4px; border-bottom: 1px solid #eeeeee; white-space: nowrap; }
th { color: #666; font-weight: normal; }
.swatch { display: inline-block; width: 10px; height: 10px; border-radius: 50%; margin-right: 5px;
          vertical-align: -1px; }
.swatch.box { border-radius: 2px; }
.swatch.bar { width: 18px; height: 4px; border-radius: 1px; vertical-align: 2px; }
#legend ul { list-style: none; padding: 0; margin: 0; font-size: 13px; columns: 2; }
#legend li { margin: 2px 0; }
.note { color: #777; font-size: 12px; }
.index { color: #777; }
#step-violations { margin: 6px 0 2px; padding: 4px 6px; border-left: 3px solid #ff0000; background: #fff0f0;
                   font-size: 12px; word-break: break-word; }
#step-violations:empty { display: none; }
#step-violations .rule { font-weight: bold; color: #b00000; }
)CSS";

constexpr const char* kScript = R"JS(
(function () {
    'use strict';
    var data = JSON.parse(document.getElementById('plan-data').textContent);
    var NS = 'http://www.w3.org/2000/svg';
    var FRAME_MS = 40;
    var steps = data.plan ? data.plan.steps : [];
    var count = steps.length;
    var style = data.style;
    var colors = style.colors;
    var digits = Math.max(style.decimals, 3);
    var keySet = {};
    // The verdict's violations by step (a plan checked by cmgp plan or cmgp render).
    var violationsAt = {};
    ((data.plan && data.plan.violations) || []).forEach(function (v) {
        (violationsAt[v.step] = violationsAt[v.step] || []).push(v);
    });
    var state = {step: 0, position: 0, playing: false, speed: 1, last: 0, timer: null};

    function $(id) { return document.getElementById(id); }
    function fixed(v, d) {
        var t = v.toFixed(d);
        return /^-0(\.0*)?$/.test(t) ? t.substring(1) : t;
    }
    function pair(v, d) { return fixed(v[0], d) + ', ' + fixed(v[1], d); }
    function apply(pose, p) {
        var c = Math.cos(pose[2]), s = Math.sin(pose[2]);
        return [pose[0] + c * p[0] - s * p[1], pose[1] + s * p[0] + c * p[1]];
    }
    function rotate(theta, v) {
        var c = Math.cos(theta), s = Math.sin(theta);
        return [c * v[0] - s * v[1], s * v[0] + c * v[1]];
    }
    // [normal, tangential] in the frame of normal n (t = (n_y, -n_x)) -> the same frame as n.
    function fromContactFrame(n, f) { return [f[0] * n[0] + f[1] * n[1], f[0] * n[1] - f[1] * n[0]]; }
    function scaled(v) { return [v[0] * style.force_scale, v[1] * style.force_scale]; }
    function drawable(f) { return style.force_scale > 0 && Math.hypot(f[0], f[1]) >= style.min_force; }
    function arrow(tail, v) {
        var len = Math.hypot(v[0], v[1]);
        var d = [v[0] / len, v[1] / len], e = [-d[1], d[0]];
        var w = style.arrow_half_width, hw = 3 * w, hl = Math.min(2.5 * hw, 0.5 * len);
        var tip = [tail[0] + v[0], tail[1] + v[1]];
        var base = [tip[0] - hl * d[0], tip[1] - hl * d[1]];
        function at(p, k) { return [p[0] + k * e[0], p[1] + k * e[1]]; }
        return [at(tail, w), at(base, w), at(base, hw), tip, at(base, -hw), at(base, -w), at(tail, -w)];
    }
    function pointsAttribute(list) {
        return list.map(function (p) { return fixed(p[0], digits) + ',' + fixed(p[1], digits); }).join(' ');
    }
    function make(tag, attributes, parent) {
        var node = document.createElementNS(NS, tag);
        Object.keys(attributes).forEach(function (name) { node.setAttribute(name, String(attributes[name])); });
        parent.appendChild(node);
        return node;
    }
    function clear(node) { while (node.firstChild) node.removeChild(node.firstChild); }
    function cell(row, text) {
        var td = document.createElement('td');
        td.textContent = text;
        row.appendChild(td);
        return td;
    }
    function swatch(color) {
        var span = document.createElement('span');
        span.className = 'swatch';
        span.style.background = color;
        return span;
    }

    function drawStep(k) {
        var step = steps[k];
        var outline = data.problem.outline.map(function (p) { return apply(step.pose, p); });
        $('object').setAttribute('points', pointsAttribute(outline));
        var heading = apply(step.pose, [style.orientation_length, 0]);
        ['x1', 'y1', 'x2', 'y2'].forEach(function (name, i) {
            $('object-orientation').setAttribute(name, fixed([step.pose[0], step.pose[1], heading[0], heading[1]][i],
                                                             digits));
        });
        var forces = $('dynamic-forces'), normals = $('dynamic-normals');
        var contacts = $('dynamic-contacts'), fingers = $('dynamic-fingers');
        [forces, normals, contacts, fingers].forEach(clear);
        step.env_contacts.forEach(function (c) {
            var end = [c.point[0] + style.normal_length * c.normal[0], c.point[1] + style.normal_length * c.normal[1]];
            make('line', {'class': 'normal', x1: c.point[0], y1: c.point[1], x2: end[0], y2: end[1],
                          stroke: colors.normal, 'stroke-width': style.thin_stroke}, normals);
            make('circle', {'class': 'env-contact ' + c.mode, cx: c.point[0], cy: c.point[1],
                            r: style.contact_radius, fill: colors[c.mode]}, contacts);
            if (c.force) {
                var f = fromContactFrame(c.normal, c.force);
                if (drawable(f)) {
                    make('polygon', {'class': 'force env-force', points: pointsAttribute(arrow(c.point, scaled(f))),
                                     fill: colors.env_force}, forces);
                }
            }
        });
        step.fingers.forEach(function (p, i) {
            if (!p) return;
            var w = apply(step.pose, p);
            var isNew = data.derived.new_fingers[k][i];
            make('circle', {'class': isNew ? 'finger new' : 'finger', cx: w[0], cy: w[1], r: style.finger_radius,
                            fill: isNew ? colors.new_finger : colors.finger}, fingers);
            var force = step.finger_forces ? step.finger_forces[i] : null;
            var n = data.derived.finger_normals[k][i];
            if (force && n) {
                var f = rotate(step.pose[2], fromContactFrame(n, force));
                if (drawable(f)) {
                    // The head ends on the finger disk's edge, not under the disk.
                    var v = scaled(f);
                    var back = 1 + style.finger_radius / Math.hypot(v[0], v[1]);
                    var tail = [w[0] - back * v[0], w[1] - back * v[1]];
                    make('polygon', {'class': 'force finger-force', points: pointsAttribute(arrow(tail, v)),
                                     fill: colors.finger_force}, forces);
                }
            }
        });
        $('object').setAttribute('stroke', violationsAt[k] ? colors.violation : colors.pose);
        $('centre-marker').setAttribute('cx', step.pose[0]);
        $('centre-marker').setAttribute('cy', step.pose[1]);
    }

    function fillPanel(k) {
        var step = steps[k];
        $('step-number').textContent = String(k + 1);
        $('step-index').textContent = String(k);
        $('event').textContent = step.event;
        $('pose').textContent = fixed(step.pose[0], 3) + ', ' + fixed(step.pose[1], 3) + ', ' +
                                fixed(step.pose[2], 3) + ' rad';
        $('node-flag').textContent = keySet[k] ? 'node' : '';
        var broken = $('step-violations');
        clear(broken);
        (violationsAt[k] || []).forEach(function (v) {
            var line = document.createElement('div');
            line.className = 'violation';
            var rule = document.createElement('span');
            rule.className = 'rule';
            rule.textContent = v.rule;
            line.appendChild(rule);
            line.appendChild(document.createTextNode(': ' + v.what));
            broken.appendChild(line);
        });
        document.body.setAttribute('data-violations', String((violationsAt[k] || []).length));
        var contacts = $('env-contacts').tBodies[0];
        clear(contacts);
        if (step.env_contacts.length === 0) {
            var none = document.createElement('tr');
            cell(none, 'none').colSpan = 6;
            contacts.appendChild(none);
        }
        step.env_contacts.forEach(function (c, j) {
            var row = document.createElement('tr');
            cell(row, String(j));
            cell(row, data.derived.contact_obstacles[k][j]);
            cell(row, pair(c.point, 3));
            cell(row, pair(c.normal, 2));
            var mode = cell(row, c.mode);
            mode.className = 'mode mode-' + c.mode;
            mode.insertBefore(swatch(colors[c.mode]), mode.firstChild);
            cell(row, c.force ? pair(c.force, 3) : '\u2014');
            contacts.appendChild(row);
        });
        var fingers = $('fingers').tBodies[0];
        clear(fingers);
        step.fingers.forEach(function (p, i) {
            var row = document.createElement('tr');
            cell(row, String(i));
            cell(row, p ? pair(p, 3) : 'not touching');
            var force = step.finger_forces ? step.finger_forces[i] : null;
            cell(row, force ? pair(force, 3) : '\u2014');
            if (data.derived.new_fingers[k][i]) row.className = 'new';
            fingers.appendChild(row);
        });
    }

    function show(k) {
        state.step = k;
        drawStep(k);
        fillPanel(k);
        $('slider').value = String(k);
        document.body.setAttribute('data-step', String(k));
    }
    function stopTimer() {
        if (state.timer !== null) clearTimeout(state.timer);
        state.timer = null;
    }
    function setPlaying(on) {
        stopTimer();
        state.playing = on && count > 1;
        if (state.playing && state.step >= count - 1) {
            state.position = 0;
            show(0);
        }
        document.body.setAttribute('data-playing', String(state.playing));
        $('play').textContent = state.playing ? 'Pause' : 'Play';
        if (state.playing) {
            state.last = performance.now();
            state.timer = setTimeout(tick, FRAME_MS);
        }
    }
    function tick() {
        state.timer = null;
        if (!state.playing) return;
        var now = performance.now();
        state.position = Math.min(count - 1, state.position +
                                  (now - state.last) / 1000 * data.playback.steps_per_second * state.speed);
        state.last = now;
        var k = Math.floor(state.position);
        if (k !== state.step) show(k);
        document.body.setAttribute('data-step', String(state.step));
        if (state.position >= count - 1) {
            setPlaying(false);
            return;
        }
        state.timer = setTimeout(tick, FRAME_MS);
    }
    function jump(k) {
        setPlaying(false);
        state.position = Math.max(0, Math.min(count - 1, k));
        show(state.position);
    }
    function toggleLayer(checkboxId, layerId) {
        var box = $(checkboxId);
        if (!box) return;
        var update = function () { $(layerId).style.display = box.checked ? '' : 'none'; };
        box.addEventListener('change', update);
        update();
    }
    function setSpeed(value) {
        var speed = Number(value);
        if (!(speed > 0) || !isFinite(speed)) return;
        var select = $('speed');
        var known = Array.prototype.some.call(select.options, function (o) { return Number(o.value) === speed; });
        if (!known) {
            var option = document.createElement('option');
            option.value = String(speed);
            option.textContent = speed + '\u00d7';
            select.appendChild(option);
        }
        select.value = Array.prototype.filter.call(select.options, function (o) {
            return Number(o.value) === speed;
        })[0].value;
        state.speed = speed;
        document.body.setAttribute('data-speed', String(speed));
    }
    function urlOptions() {
        var result = {};
        var text = location.search.replace(/^\?/, '') + '&' + location.hash.replace(/^#/, '');
        text.split('&').forEach(function (token) {
            if (!token) return;
            var i = token.indexOf('=');
            if (i < 0) result[decodeURIComponent(token)] = true;
            else result[decodeURIComponent(token.slice(0, i))] = decodeURIComponent(token.slice(i + 1));
        });
        return result;
    }

    toggleLayer('show-path', 'path-layer');
    toggleLayer('show-poses', 'poses-layer');
    toggleLayer('show-tree', 'tree-layer');
    toggleLayer('show-violations', 'violations-layer');
    if (count === 0) {
        ['play', 'step-back', 'step-forward', 'slider', 'speed'].forEach(function (id) { $(id).disabled = true; });
        $('object').style.display = 'none';
        document.body.setAttribute('data-step', '0');
        return;
    }
    data.derived.key_steps.forEach(function (k) { keySet[k] = true; });
    $('play').addEventListener('click', function () { setPlaying(!state.playing); });
    $('step-back').addEventListener('click', function () { jump(state.step - 1); });
    $('step-forward').addEventListener('click', function () { jump(state.step + 1); });
    $('slider').addEventListener('input', function () { jump(Number($('slider').value)); });
    $('speed').addEventListener('change', function () { setSpeed($('speed').value); });
    document.addEventListener('keydown', function (event) {
        // Form controls handle their own keys: a focused button clicks on Space, a slider or a
        // select moves on the arrow keys.
        var tag = event.target && event.target.tagName;
        if (tag === 'SELECT' || tag === 'INPUT' || (tag === 'BUTTON' && event.key === ' ')) return;
        if (event.key === ' ') { setPlaying(!state.playing); event.preventDefault(); }
        else if (event.key === 'ArrowLeft') jump(state.step - 1);
        else if (event.key === 'ArrowRight') jump(state.step + 1);
        else if (event.key === 'Home') jump(0);
        else if (event.key === 'End') jump(count - 1);
    });
    var options = urlOptions();
    if (options.speed !== undefined) setSpeed(options.speed);
    var first = options.step !== undefined ? Math.floor(Number(options.step)) : 0;
    state.position = isFinite(first) ? Math.max(0, Math.min(count - 1, first)) : 0;
    show(state.position);
    if (options.autoplay) setPlaying(true);
})();
)JS";

}  // namespace

std::string renderHtml(const Problem& problem, const Plan* plan, const PlanningTree* tree) {
    internal::validateRenderInputs(plan, tree);
    const internal::SvgScene scene(problem, plan, tree);
    const internal::SceneBox& box = scene.box();
    const internal::DrawingSizes& sizes = scene.sizes();
    const bool hasPlan = plan != nullptr && !plan->steps.empty();
    const bool hasTree = tree != nullptr && !tree->edges.empty();
    const std::size_t stepCount = hasPlan ? plan->steps.size() : 0;
    const std::string name = internal::xmlEscape(problem.name);

    std::ostringstream out;
    out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
        << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
        << "<title>cmgp: " << name << "</title>\n<style>" << kStyleSheet << "</style>\n</head>\n"
        << "<body data-step=\"0\" data-violations=\"0\" data-playing=\"false\" data-speed=\""
        << speedLabel(kDefaultSpeed) << "\">\n";

    // The scene, drawn once; the current step is drawn into #dynamic by the script.
    out << "<div id=\"view\">\n<svg id=\"scene-svg\" xmlns=\"http://www.w3.org/2000/svg\" viewBox=\""
        << scene.viewBox(0.0, 0.0) << "\" preserveAspectRatio=\"xMidYMid meet\">\n"
        << "<rect class=\"background\" x=\"" << scene.number(box.min.x()) << "\" y=\"" << scene.number(-box.max.y())
        << "\" width=\"" << scene.number(box.width()) << "\" height=\"" << scene.number(box.height())
        << "\" fill=\"#ffffff\"/>\n<g id=\"scene\" transform=\"scale(1,-1)\">\n";
    scene.writeEnvironment(out);
    scene.writeWorkspaces(out);
    scene.writeGoalRegion(out);
    out << "<g id=\"tree-layer\" style=\"display:none\">\n";
    scene.writeTree(out, "");
    out << "</g>\n<g id=\"path-layer\">\n";
    scene.writeCenterPath(out);
    out << "</g>\n<g id=\"poses-layer\" fill=\"" << internal::kPoseFill << "\" fill-opacity=\"0.1\" stroke=\""
        << internal::kPoseColor << "\" stroke-opacity=\"0.35\" stroke-width=\"" << scene.number(sizes.faintStroke)
        << "\">\n";
    for (const std::size_t k : scene.keySteps()) {
        scene.writeOutline(out, plan->steps[k].pose, "key-pose", " data-step=\"" + std::to_string(k) + "\"");
    }
    out << "</g>\n<g id=\"violations-layer\">\n";
    scene.writeViolations(out);
    out << "</g>\n";
    scene.writeStartAndGoal(out);
    out << "<g id=\"dynamic\">\n<polygon id=\"object\" points=\"\" fill=\"" << internal::kPoseFill
        << "\" fill-opacity=\"0.55\" stroke=\"" << internal::kPoseColor << "\" stroke-width=\""
        << scene.number(sizes.keyStroke) << "\" stroke-linejoin=\"round\"/>\n"
        << "<line id=\"object-orientation\" class=\"orientation\" x1=\"0\" y1=\"0\" x2=\"0\" y2=\"0\" stroke=\""
        << internal::kPoseColor << "\" stroke-width=\"" << scene.number(sizes.keyStroke)
        << "\" stroke-linecap=\"round\"" << (hasPlan ? "" : " style=\"display:none\"") << "/>\n"
        << "<g id=\"dynamic-forces\"></g>\n<g id=\"dynamic-normals\"></g>\n<g id=\"dynamic-contacts\"></g>\n"
        << "<g id=\"dynamic-fingers\"></g>\n<circle id=\"centre-marker\" cx=\"0\" cy=\"0\" r=\""
        << scene.number(0.5 * sizes.contactRadius) << "\" fill=\"" << internal::kPathColor << "\""
        << (hasPlan ? "" : " style=\"display:none\"") << "/>\n</g>\n</g>\n</svg>\n</div>\n";

    // The side panel: controls, the current step, the legend.
    out << "<aside id=\"side\">\n<h1>" << name << "</h1>\n<p class=\"subtitle\">";
    if (hasPlan) {
        out << stepCount << " steps, " << (plan->solved ? "solved" : "not solved");
        if (!plan->planner.name.empty()) out << " (" << internal::xmlEscape(plan->planner.name) << ")";
        if (plan->verdict) {
            const std::size_t count = plan->verdict->violations.size();
            out << (count == 0 ? "; valid" : "; invalid: " + std::to_string(count) + " violations at " +
                                                 std::to_string(scene.violatingSteps().size()) + " steps");
        }
    } else {
        out << "scene only: no plan";
    }
    out << "</p>\n<div id=\"controls\">\n<div class=\"buttons\">"
        << "<button id=\"step-back\" type=\"button\" title=\"Step back (Left arrow)\">&#9664;&#9664;</button>"
        << "<button id=\"play\" type=\"button\" title=\"Play / pause (Space)\">Play</button>"
        << "<button id=\"step-forward\" type=\"button\" title=\"Step forward (Right arrow)\">&#9654;&#9654;</button>"
        << "</div>\n<input id=\"slider\" type=\"range\" min=\"0\" max=\"" << (stepCount > 0 ? stepCount - 1 : 0)
        << "\" step=\"1\" value=\"0\" aria-label=\"step\">\n<div class=\"options\">\n"
        << "<label>Speed <select id=\"speed\">";
    for (const double speed : kSpeeds) {
        out << "<option value=\"" << speedLabel(speed) << "\"" << (speed == kDefaultSpeed ? " selected" : "") << ">"
            << speedLabel(speed) << "&#215;</option>";
    }
    out << "</select></label>\n"
        << "<label><input id=\"show-path\" type=\"checkbox\" checked> centre path</label>\n"
        << "<label><input id=\"show-poses\" type=\"checkbox\" checked> node poses</label>\n";
    if (hasTree) out << "<label><input id=\"show-tree\" type=\"checkbox\"> planning tree</label>\n";
    if (!scene.violatingSteps().empty()) {
        out << "<label><input id=\"show-violations\" type=\"checkbox\" checked> rule violations</label>\n";
    }
    out << "</div>\n</div>\n";

    out << "<section id=\"panel\">\n"
        // Counted from 1 here; `cmgp check`, the plan file and #step=N count from 0 (the index).
        << "<div class=\"row\"><span class=\"label\">Step</span><span id=\"step-number\">" << (hasPlan ? 1 : 0)
        << "</span> of <span id=\"step-count\">" << stepCount << "</span> <span class=\"index\">(index "
        << "<span id=\"step-index\">0</span>)</span><span id=\"node-flag\"></span></div>\n"
        << "<div id=\"step-violations\"></div>\n"
        << "<div class=\"row\"><span class=\"label\">Event</span><span id=\"event\">" << (hasPlan ? "" : "none")
        << "</span></div>\n<div class=\"row\"><span class=\"label\">Pose</span><span id=\"pose\"></span></div>\n"
        << "<h2>Environment contacts</h2>\n<table id=\"env-contacts\"><thead><tr><th>#</th><th>obstacle</th><th>point [m]</th>"
        << "<th>normal</th><th>mode</th><th>force [n, t] N</th></tr></thead><tbody></tbody></table>\n"
        << "<h2>Fingers</h2>\n<table id=\"fingers\"><thead><tr><th>#</th><th>point (body) [m]</th>"
        << "<th>force [n, t] N</th></tr></thead><tbody></tbody></table>\n</section>\n";

    const auto item = [&](const std::string& swatchClass, const std::string& color, const std::string& label) {
        out << "<li><span class=\"swatch" << swatchClass << "\" style=\"background:" << color << "\"></span>" << label
            << "</li>\n";
    };
    out << "<section id=\"legend\">\n<h2>Legend</h2>\n<ul>\n";
    for (const ContactState mode : internal::legendModes()) {
        item("", internal::modeColor(mode), contactStateName(mode));
    }
    item("", internal::kFingerColor, "finger");
    item("", internal::kNewFingerColor, "relocated finger");
    item(" bar", internal::kEnvForceColor, "env force");
    item(" bar", internal::kFingerForceColor, "finger force");
    item(" box", internal::kStartColor, "start");
    item(" box", internal::kGoalColor, "goal");
    item(" box", internal::kEnvironmentFill, "environment");
    if (!problem.fingerWorkspaces.empty()) item(" box", internal::kWorkspaceColor, "finger workspace");
    item(" bar", internal::kPathColor, "centre path");
    if (hasTree) item(" bar", internal::kTreeColor, "planning tree");
    if (!scene.violatingSteps().empty()) item(" box", internal::kViolationColor, "violates a rule");
    out << "</ul>\n<p class=\"note\">Forces: the " << scene.forceReferenceName() << " ("
        << scene.number(sizes.forceReference) << " N) is drawn " << scene.number(problem.characteristicLength())
        << " m long. Contact modes are those of the motion to the next step.</p>\n</section>\n</aside>\n";

    out << "<script type=\"application/json\" id=\"plan-data\">" << scriptSafeJson(viewerData(problem, plan, scene))
        << "</script>\n<script>" << kScript << "</script>\n</body>\n</html>\n";
    return out.str();
}

}  // namespace cmgp
