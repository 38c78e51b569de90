// The markup of a <pathmanifold-lab>'s shadow root: static, no data (everything the user
// or a link brings is set as text or values by the panels). Each panel's elements carry
// data-panel naming it, so the `controls` attribute can show or hide it; the hooks the
// tests and host pages use (data-testid, data-handle, role=alert) are docs/scenario.md's.

export const PANELS = ['transport', 'phase', 'explain', 'summaries', 'compare', 'parameters', 'basin', 'show', 'share', 'plots'];

export const TEMPLATE = `
<div class="lab">
  <div class="layout">
    <section class="stage" aria-label="World view">
      <div class="toolbar" data-panel="parameters">
        <label class="preset-pick"><span>Preset</span> <select data-testid="preset">
            <option value="fig5">Fig. 5 posture regulation</option>
            <option value="fig6">Fig. 6 trajectory tracking</option>
            <option value="path">Path following</option>
            <option value="waypoints">Waypoint trajectory</option>
            <option value="zones">Zone 2/3 starts, intermediate goals</option>
            <option value="compare">Compare controllers</option>
            <option value="custom" hidden>Custom</option>
          </select>
        </label>
        <span class="history">
          <button type="button" data-testid="undo" title="Undo the last edit (Ctrl+Z)" aria-label="Undo" disabled>↶</button>
          <button type="button" data-testid="redo" title="Redo (Ctrl+Shift+Z)" aria-label="Redo" disabled>↷</button>
          <button type="button" data-testid="reset-to-preset">Reset to preset</button>
          <button type="button" data-testid="reset-to-link" title="Back to the scenario the page was opened with" hidden>Reset to link</button>
        </span>
      </div>
      <div class="world-wrap" tabindex="-1">
        <canvas data-testid="world" class="world" aria-label="World view: drag the robots' start poses and the goal"></canvas>
        <p class="loading" data-testid="loading" role="status">Loading the simulator…</p>
        <div class="handles" aria-label="Draggable handles"></div>
        <p class="said" data-testid="handle-said" aria-live="polite"></p>
        <p class="geometry-values" data-testid="geometry-values" aria-live="off" hidden></p>
        <details class="key" data-testid="key" hidden><summary>Key</summary><ul class="key-list"></ul></details>
        <div class="view-buttons">
          <button type="button" data-testid="fit" title="Fit the scene in view">Fit</button>
          <button type="button" data-testid="zoom-in" title="Zoom in" aria-label="Zoom in">+</button>
          <button type="button" data-testid="zoom-out" title="Zoom out" aria-label="Zoom out">−</button>
          <button type="button" data-testid="fullscreen" title="Full screen (Esc leaves it)" aria-label="Full screen" aria-pressed="false" hidden><svg viewBox="0 0 16 16" width="13" height="13" aria-hidden="true"><path d="M1 6V1h5M10 1h5v5M15 10v5h-5M6 15H1v-5" fill="none" stroke="currentColor" stroke-width="2"/></svg></button>
        </div>
        <p class="wheel-hint" data-testid="wheel-hint" aria-hidden="true" hidden></p>
      </div>
      <p class="caption" data-testid="caption" hidden></p>
      <div class="transport" data-panel="transport" role="group" aria-label="Play controls">
        <button type="button" data-testid="play" aria-label="Play"><span aria-hidden="true">▶</span><span class="wide"> Play</span></button>
        <button type="button" data-testid="reset" aria-label="Reset to t = 0" title="Back to t = 0"><span class="narrow" aria-hidden="true">❙◀</span><span class="wide">Reset</span></button>
        <input type="range" data-testid="scrub" aria-label="Time" min="0" max="60" step="0.01" value="0">
        <output data-testid="clock" class="clock">0.00 s</output>
        <select data-testid="speed" aria-label="Playback speed">
          <option value="0.5">0.5×</option><option value="1">1×</option><option value="2">2×</option>
          <option value="5" selected>5×</option><option value="10">10×</option><option value="20">20×</option>
        </select>
        <button type="button" data-testid="reset-link" class="reset-link" title="Back to the scenario of the link" aria-label="Reset to the link's scenario" hidden disabled>↺<span class="wide"> Link</span></button>
        <a data-testid="open-lab" class="open-lab" target="_blank" rel="noopener" title="Open this scenario in the full lab" aria-label="Open in the full lab (new tab)" hidden><span class="wide">Full lab </span><span class="narrow">Lab </span><span aria-hidden="true">↗</span></a>
      </div>
      <!-- Under the view and the play controls, so that a message moves neither the canvas
           under the pointer nor the play button under the finger. -->
      <div role="alert" class="alert" data-testid="alert" hidden></div>
      <div role="status" class="notice" data-testid="notice" hidden></div>
      <nav class="jump" data-panel="parameters" data-testid="jump" aria-label="Sections of the lab">
        <span>Go to</span><button type="button" data-to="panel">Parameters</button><button type="button" data-to="phase-portrait">Phase portrait</button><button type="button" data-to="law">The law</button><button type="button" data-to="summaries">Runs</button><button type="button" data-to="plots">Plots</button>
      </nav>
      <div class="kappa-note" data-panel="summaries" data-testid="kappa-note" role="note" hidden><div class="lines"></div><button type="button" class="more" data-testid="kappa-more" aria-expanded="false" hidden>more</button></div>
      <p class="duration-note" data-panel="summaries" data-testid="duration-note" role="note" hidden></p>
      <p class="hint drag-rule" data-panel="parameters">Drag a robot to move it alone; <span data-testid="drag-rule-what">drag the goal (or the path's start) and every robot moves with it</span>; click a path to select its robot.<span class="keys-hint"> <kbd>Space</kbd> plays, <kbd>←</kbd>/<kbd>→</kbd> step 0.1 s, <kbd>Ctrl</kbd>+<kbd>Z</kbd> undoes.</span></p>
      <section class="phase" data-panel="phase" data-testid="phase-portrait" aria-label="Phase portrait">
        <h2>Phase portrait <small>the state converging along the manifold</small> <button type="button" class="save" data-testid="phase-png" title="Save the two planes as a PNG, at twice their size on screen">PNG</button></h2>
        <div class="phase-planes">
          <figure data-plane="theta-e"><div class="plane-box"><canvas class="phase-base" aria-label="Every robot's state in the (θ, e) plane with the manifold e = 2r|sin θ|"></canvas><canvas class="phase-dots" aria-hidden="true"></canvas></div>
            <figcaption><span class="k"><i class="k-manifold"></i><span>manifold z<sub>1</sub> = 0: e = 2r|sin θ|, r = <span data-r></span> m</span></span><span class="k"><i class="k-zone3"></i><span>Zone 3: z<sub>1</sub> ≤ 0</span></span></figcaption></figure>
          <figure data-plane="z1-z2"><div class="plane-box"><canvas class="phase-base" aria-label="Every robot's state in the (z₁, z₂) plane"></canvas><canvas class="phase-dots" aria-hidden="true"></canvas></div>
            <figcaption><span class="k"><i class="k-manifold dashed"></i><span>z<sub>1</sub> = 0: on the circle</span></span><span class="k"><i class="k-zone3"></i><span>Zone 3</span></span><span class="k"><b>×</b><span>goal: z<sub>1</sub> = z<sub>2</sub> = 0</span></span></figcaption></figure>
        </div>
        <p class="hint" data-testid="phase-note"></p>
      </section>
      <div class="teach" data-panel="explain">
        <section class="explain" data-testid="explain" aria-label="About this scenario"></section>
        <section class="law" data-testid="law" aria-label="The law with the selected robot's values" hidden>
          <p class="law-idea" data-testid="law-idea"></p><p class="law-head"></p><div class="law-body"></div><p class="hint law-foot"></p>
        </section>
        <details class="glossary" data-testid="glossary"><summary>Glossary: e, θ, α, z<sub>1</sub>, z<sub>2</sub>, circles, zones, rate, IG, …</summary><dl></dl></details>
      </div>
      <ol class="summaries" data-panel="summaries" data-testid="summaries" aria-label="Run summaries"></ol>
      <p class="hint more-runs" data-testid="more-runs" hidden></p>
      <div class="compare-wrap" data-panel="compare" data-testid="compare-wrap" hidden>
        <div class="controller-legend" data-testid="controller-legend"></div>
        <p class="hint scroll-hint" data-testid="scroll-hint">⇆ The table is wider than its box: scroll it sideways.</p>
        <table class="compare-table" data-testid="compare-table">
          <thead><tr></tr></thead>
          <tbody></tbody>
        </table>
      </div>
    </section>

    <aside class="panel" data-testid="panel" aria-label="Parameters">
      <div class="warnings" data-testid="warnings" role="note" hidden></div>
      <fieldset data-panel="show">
        <legend>Show</legend>
        <label class="check"><input name="show.manifold" type="checkbox" checked> manifold circles I, II</label>
        <label class="check"><input name="show.geometry" type="checkbox"> geometry e, θ, α of the selected robot</label>
        <label class="row"><span>path colour</span> <select name="show.colors"><option value="kappa">|κ|/κmax</option><option value="robot">robot</option></select></label>
        <label class="check"><input name="show.zones" type="checkbox"> Zone 1/2/3 overlay (posture)</label>
        <span class="zone-key" data-testid="zone-key" aria-hidden="true"><span><i class="z1" data-code="1"></i>1</span> <span><i class="z2" data-code="2"></i>2</span> <span><i class="z3" data-code="3"></i>3</span></span>
        <progress data-testid="zone-progress" max="1" value="0" hidden></progress>
      </fieldset>
      <div data-panel="parameters">
        <fieldset data-block="task">
          <legend>Task</legend>
          <label class="row"><span>Type</span> <select name="task.type">
              <option value="posture">Posture regulation</option>
              <option value="trajectory">Trajectory tracking</option>
              <option value="path">Path following</option>
            </select>
          </label>
          <label class="row" data-for="trajectory path"><span>Path</span> <select name="task.path.type">
              <option value="arc">Arc</option><option value="line">Line</option><option value="waypoints">Waypoints</option>
            </select>
          </label>
          <label class="row" data-for="trajectory path"><span>v<sub>des</sub> [m/s]</span> <input name="task.speed" type="number" step="0.01" min="0"></label>
          <label class="row" data-for="arc"><span>κ<sub>des</sub> [1/m]</span> <input name="task.path.curvature" type="number" step="0.1"></label>
          <label class="row" data-for="path"><span>wait distance [m]</span> <input name="task.wait_distance" type="number" step="0.1" min="0"></label>
          <label class="check" data-for="posture" title="By default planned for Kim–Minor only (the paper's method for its own law); other laws get them only when this is ticked"><input name="task.intermediate_goals" type="checkbox"> intermediate goals for Zone 2/3 starts</label>
        </fieldset>
        <fieldset data-block="limits">
          <legend>Limits</legend>
          <label class="row"><span>v<sub>max</sub> [m/s]</span> <input name="limits.v_max" type="number" step="0.05" min="0"></label>
          <label class="row"><span>κ<sub>max</sub> [1/m]</span> <input name="limits.kappa_max" type="number" step="0.1" min="0"></label>
        </fieldset>
        <fieldset data-block="controller">
          <legend>Controller</legend>
          <label class="check"><input name="gains.manual" type="checkbox"> manual gains (else the paper's rule)</label>
          <label class="row" data-for="manual"><span>k<sub>1</sub> [m/s]</span> <input name="controller.k1" type="number" step="0.05" min="0"></label>
          <label class="row" data-for="manual"><span>k<sub>2</sub> [rad/s]</span> <input name="controller.k2" type="number" step="0.05" min="0"></label>
          <p class="hint" data-for="manual">One k<sub>1</sub>, k<sub>2</sub> for every robot, filled in from robot 0's: the paper's rule gives each robot its own k<sub>2</sub> through tanh(1/z<sub>1</sub>(0)).</p>
          <label class="row"><span>radius r [m]</span> <input name="controller.radius" type="number" step="0.01" min="0" placeholder="1/κmax"></label>
        </fieldset>
        <fieldset data-block="actuator sim">
          <legend>Actuator &amp; integration</legend>
          <label class="row"><span>Actuator</span> <select name="actuator.type"><option value="ideal">Ideal</option><option value="first_order">First-order cascade</option><option value="steering">Steering (car-like)</option></select>
          </label>
          <label class="row" data-for="first_order steering"><span>τ<sub>v</sub> [s]</span> <input name="actuator.tau_v" type="number" step="0.05" min="0"></label>
          <label class="row" data-for="first_order"><span>τ<sub>ω</sub> [s]</span> <input name="actuator.tau_omega" type="number" step="0.05" min="0"></label>
          <label class="row" data-for="steering"><span>τ<sub>κ</sub> [s]</span> <input name="actuator.tau_kappa" type="number" step="0.05" min="0"></label>
          <label class="row" data-for="steering"><span>κ<sub>0</sub> [1/m]</span> <input name="actuator.kappa0" type="number" step="0.1"></label>
          <label class="row"><span>dt [s]</span> <select name="sim.dt"><option value="0.001">0.001</option><option value="0.005">0.005</option><option value="0.01">0.01</option><option value="0.02">0.02</option></select>
          </label>
          <p class="hint">The presets' adaptive integrator picks its own steps (an error of 1e-8 m a step): dt sets the recording (a sample every 2 dt) and the shortest step (dt / 1000). RK4 (Astolfi's law, or a document's <code>"rk4"</code>) steps at dt.</p>
          <label class="row"><span>duration [s]</span> <input name="sim.duration" type="number" step="5" min="1"></label>
        </fieldset>
        <fieldset data-testid="compare" data-block="controllers">
          <legend>Compare controllers</legend>
          <label class="check"><input name="compare.aicardi" type="checkbox"> Aicardi et al. 1995</label>
          <label class="check"><input name="compare.astolfi" type="checkbox"> Astolfi 1999 (the textbook form)</label>
          <label class="check"><input name="compare.park_kuipers" type="checkbox"> Park &amp; Kuipers 2011 (as ROS 2 runs it)</label>
          <label class="check" data-for="trajectory path"><input name="compare.kanayama" type="checkbox"> Kanayama et al. 1990</label>
          <p class="hint">Same starts, default published gains; none of them knows κ<sub>max</sub>.</p>
        </fieldset>
      </div>
      <fieldset data-panel="basin" data-testid="basin">
        <legend>Basin map</legend>
        <label class="row"><span>Controller</span> <select name="basin.controller"></select></label>
        <label class="row"><span>start heading [°]</span> <input name="basin.heading" type="number" step="15" value="0"></label>
        <label class="row"><span>cells</span> <select name="basin.cells"><option>11</option><option selected>21</option><option>31</option><option>64</option></select></label>
        <div class="buttons"><button type="button" data-testid="basin-run">Compute</button><button type="button" data-testid="basin-cancel" disabled>Cancel</button><button type="button" data-testid="basin-clear">Clear</button></div>
        <progress data-testid="basin-progress" max="1" value="0" hidden></progress>
        <span class="zone-key" data-testid="basin-key" aria-hidden="true"><span><i class="b1" data-code="1"></i>converged within limits</span> <span><i class="b2" data-code="2"></i>over a limit</span> <span><i class="b3" data-code="3"></i>not converged</span></span>
        <p class="hint" data-testid="basin-direct" hidden>Each cell runs the law straight from its start, without intermediate goals: what the law itself does. The robots here plan them, so a robot may converge within the limits on a cell that is not green.</p>
        <p class="hint" data-testid="basin-partial" hidden>Stopped before its last row: the map shows only the rows computed so far.</p>
        <p class="hint stale" data-testid="basin-stale" hidden>This map is for an earlier scenario (drawn faded): Compute again.</p>
      </fieldset>
      <div class="buttons" data-panel="parameters">
        <button type="button" data-testid="add-robot">Add robot</button>
        <button type="button" data-testid="remove-robot">Remove robot</button>
      </div>
      <fieldset data-panel="share">
        <legend>Share &amp; export</legend>
        <div class="share"><input data-testid="share-link" readonly aria-label="Share link"><button type="button" data-testid="share">Copy link</button></div>
        <div class="buttons">
          <button type="button" data-testid="export-png">PNG</button>
          <select data-testid="png-scale" aria-label="PNG scale" title="PNG scale (times the on-screen size)"><option value="1">1×</option><option value="2" selected>2×</option><option value="3">3×</option><option value="4">4×</option></select>
          <button type="button" data-testid="export-svg">SVG</button>
          <button type="button" data-testid="export-csv">CSV</button>
          <button type="button" data-testid="export-json">JSON</button>
        </div>
        <p class="export-offer" data-testid="export-offer" role="status" hidden><span></span> <button type="button" data-testid="export-save">Save it</button> <button type="button" data-testid="export-discard">Discard</button></p>
        <p class="hint">Embed: add <code>?embed=1</code> to the link for an iframe with only the canvas and play controls, or use <code>&lt;pathmanifold-lab&gt;</code>.</p>
      </fieldset>
    </aside>

    <section class="plots" data-panel="plots" data-testid="plots" aria-label="Plots">
      <h2>States <small data-testid="plot-robot"></small> <span class="saves"><button type="button" class="save" data-testid="plots-svg" title="Save the three plots as an SVG figure (vectors, for papers)">SVG</button><button type="button" class="save" data-testid="plots-png" title="Save the three plots as a PNG at twice their size (for slides)">PNG</button></span></h2><div class="plot" data-plot="states"></div>
      <h2>Commands</h2><div class="plot" data-plot="commands"></div>
      <h2>Distance error e (log)</h2><div class="plot" data-plot="error"></div>
      <p class="hint" data-testid="plots-hint">Click a plot to go to that time, or drag along it to scrub.</p>
    </section>
  </div>
  <!-- Sticks to the bottom of the screen while the lab is scrolled past its view (a phone). -->
  <div class="jump-dock" data-panel="parameters"><button type="button" class="jump-view" data-testid="jump-view" hidden>↑ View</button></div>
</div>`;
