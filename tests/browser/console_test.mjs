// The task console in a real browser (headless Chromium driven by playwright-core).
//
//   node console_test.mjs <scenario> <console url> <screenshot dir>
//
// Scenarios:
//   perform  the whole suite runs: bad shapes are refused next to them, a circular cut is drawn,
//            confirmed, planned with motions (chapter 6, flat table) and performed on sim_baxter,
//            pressing Regrasp at every prompt; the page is checked at each stage. CONSOLE_TEST_CONTACTS,
//            CONSOLE_TEST_SAMPLES and CONSOLE_TEST_MASS change the planning problem.
//   down     only task_intake runs: the page says the planner and the bridge are not running and
//            keeps planning and performing off, while drawing and confirming still work; expert
//            mode refuses a bad operation model and saves a good one.
//
// Exit 0 when every check passed; the screenshots stay in <screenshot dir>.
import { chromium } from "playwright-core";
import fs from "node:fs";
import path from "node:path";

const [scenario, url, shots] = process.argv.slice(2);
if (!scenario || !url || !shots) {
  console.error("usage: node console_test.mjs <perform|down> <url> <screenshot dir>");
  process.exit(2);
}
fs.mkdirSync(shots, { recursive: true });

const CHROMIUM = process.env.CHROMIUM || "/usr/bin/chromium";
const STEP_TIMEOUT = 60_000;
const PLAN_TIMEOUT = 180_000;
const EXECUTION_TIMEOUT = 420_000;

let shotNumber = 0;
async function shot(page, name) {
  shotNumber += 1;
  const file = path.join(shots, `${String(shotNumber).padStart(2, "0")}-${name}.png`);
  await page.screenshot({ path: file, fullPage: true });
  console.log(`screenshot ${file}`);
}

function check(condition, message) {
  if (!condition) throw new Error(`check failed: ${message}`);
  console.log(`ok: ${message}`);
}

/** Screen coordinates of the board point (x, y) in metres. */
async function screenAt(page, x, y) {
  return page.evaluate(([bx, by]) => {
    const svg = document.getElementById("board");
    const p = svg.createSVGPoint();
    p.x = bx;
    p.y = -by;
    const s = p.matrixTransform(svg.getScreenCTM());
    return { x: s.x, y: s.y };
  }, [x, y]);
}

async function clickBoard(page, x, y) {
  const s = await screenAt(page, x, y);
  await page.mouse.click(s.x, s.y);
}

async function text(page, selector) {
  return (await page.locator(selector).textContent()) || "";
}

async function waitText(page, selector, pattern, timeout = STEP_TIMEOUT) {
  await page.waitForFunction(
    ([sel, source]) => new RegExp(source).test(document.querySelector(sel)?.textContent || ""),
    [selector, pattern.source],
    { timeout },
  );
}

async function openConsole(browser) {
  const page = await browser.newPage({ viewport: { width: 1400, height: 1000 } });
  page.on("pageerror", (e) => { throw new Error(`error in the page: ${e.message}`); });
  page.on("console", (m) => { if (m.type() === "error") console.log(`page console: ${m.text()}`); });
  await page.goto(url);
  await page.waitForFunction(() => Number(document.body.dataset.revision) > 0, null, { timeout: STEP_TIMEOUT });
  return page;
}

async function serviceRunning(page, name, running, timeout = STEP_TIMEOUT) {
  await page.waitForFunction(
    ([id, up]) => document.getElementById(id)?.classList.contains(up ? "up" : "down"),
    [`svc-${name}`, running],
    { timeout },
  );
}

async function shapeIssue(page, k) {
  return text(page, `#shapes li[data-shape="${k}"] .issue`);
}

/** A hole off the board, a zero-length cut and a huge circle are refused next to each shape. */
async function refusesBadInput(page) {
  await page.check('input[name="tool"][value="drill"]');
  await clickBoard(page, 0.33, 0.0); // in the table margin beyond the 0.30 m half-length
  await waitText(page, '#shapes li[data-shape="0"] .issue', /off the board/);
  check(await page.locator("#confirm").isDisabled(), "a hole off the board keeps confirm off");
  await page.check('input[name="tool"][value="cutter"]');
  await page.check('input[name="mode"][value="line"]');
  await clickBoard(page, 0.1, 0.1);
  await clickBoard(page, 0.1, 0.1);
  await waitText(page, '#shapes li[data-shape="1"] .issue', /mm long/);
  const zeroLength = await shapeIssue(page, 1);
  check(/0\.0 mm long/.test(zeroLength), `a zero-length cut is refused next to it: ${zeroLength}`);
  await shot(page, "bad-input");
  await page.locator('#shapes li[data-shape="1"] .delete').click();
  await page.locator('#shapes li[data-shape="0"] .delete').click();
  await page.waitForFunction(() => document.querySelectorAll("#shapes li").length === 0);
}

/** Draws the thesis' circular cut (radius 0.12 m, 20 cuts), trying a huge count first. */
async function drawsCircularCut(page) {
  if (process.env.CONSOLE_TEST_MASS) {
    await page.locator("#mass").fill(process.env.CONSOLE_TEST_MASS);
    await page.locator("#mass").dispatchEvent("change");
  }
  await page.check('input[name="tool"][value="cutter"]');
  await page.check('input[name="mode"][value="circle"]');
  await clickBoard(page, 0.0, 0.0);
  await clickBoard(page, 0.12, 0.0);
  await page.waitForFunction(() => document.querySelectorAll("#shapes li").length === 1);
  const radius = Number(await page.locator('#shapes li[data-shape="0"] input').nth(2).inputValue());
  check(Math.abs(radius - 0.12) < 0.004, `the circle drawn has radius ${radius} m`);
  await page.locator('#shapes li[data-shape="0"] input').nth(2).fill("0.12");
  await page.locator('#shapes li[data-shape="0"] input').nth(2).dispatchEvent("change");
  const count = page.locator('#shapes li[data-shape="0"] input.count');
  await count.fill("100000");
  await count.dispatchEvent("change");
  await waitText(page, '#shapes li[data-shape="0"] .issue', /more than the \d+ allowed/);
  check(await page.locator("#confirm").isDisabled(), "a huge number of operations keeps confirm off");
  await count.fill("20");
  await count.dispatchEvent("change");
  await waitText(page, "#summary", /^20 operations$/);
  check((await shapeIssue(page, 0)) === "", "the 20-cut circle has no issue");
  const drawn = await page.locator("#board g.operation").count();
  check(drawn === 20, `the board shows ${drawn} cutting operations`);
  await shot(page, "circular-cut-drawn");
}

async function confirms(page) {
  await page.locator("#confirm").click();
  await waitText(page, "#task-message", /accepted/);
  const confirmed = await text(page, "#task-message");
  check(/^task \S+ accepted/.test(confirmed), `task confirmed: ${confirmed}`);
}

async function plans(page) {
  await page.waitForFunction(() => !document.getElementById("plan-button").disabled, null, { timeout: STEP_TIMEOUT });
  // Chapter 6 on the flat table, as the demo plans it (CONSOLE_TEST_* pick others by hand).
  const contacts = process.env.CONSOLE_TEST_CONTACTS || "environment";
  await page.selectOption("#contacts", contacts);
  if (contacts === "environment") await page.selectOption("#environment", "flat_table");
  await page.locator("#samples").fill(process.env.CONSOLE_TEST_SAMPLES || "560");
  await page.locator("#seed").fill("1");
  check(await page.locator("#motions").isChecked(), "motions are planned by default");
  await page.locator("#plan-button").click();
  await waitText(page, "#plan-message", /planning/);
  await shot(page, "planning");
  await page.waitForFunction(() => !document.getElementById("plan-result").hidden ||
    document.getElementById("plan-message").classList.contains("error"), null, { timeout: PLAN_TIMEOUT });
  check(!(await page.locator("#plan-message").getAttribute("class")).includes("error"),
    `planned without error: ${await text(page, "#plan-message")}`);
  const counts = await text(page, "#plan-counts");
  check(/\d+ configurations/.test(counts) && !/cannot be performed/.test(counts), `plan: ${counts}`);
  check(await page.locator("#plan-picture svg").count() === 1, "the plan is drawn on the board");
  check(await page.locator("#plan-steps li").count() >= 1, "the plan lists its steps");
  await shot(page, "planned");
}

async function performs(page) {
  await page.waitForFunction(() => !document.getElementById("execute").disabled, null, { timeout: STEP_TIMEOUT });
  await page.locator("#speed").fill("1");
  await page.locator("#execute").click();
  const deadline = Date.now() + EXECUTION_TIMEOUT;
  let presses = 0;
  for (;;) {
    const state = await page.waitForFunction(() => {
      const done = /^(done|stopped):/.test(document.getElementById("execute-message").textContent);
      const ready = !document.getElementById("regrasp").disabled;
      return done ? "finished" : ready ? "prompt" : null;
    }, null, { timeout: Math.max(deadline - Date.now(), 1) });
    if ((await state.jsonValue()) === "finished") break;
    const prompt = await text(page, "#prompt");
    const now = await page.locator("#perform-board g.operation.now").count();
    check(prompt.length > 0 && now > 0, `prompt ${presses + 1}: "${prompt}" with ${now} operations in red`);
    if (presses === 0) await shot(page, "first-prompt");
    await page.locator("#regrasp").click();
    presses += 1;
    await page.waitForFunction(() => document.getElementById("regrasp").disabled, null, { timeout: STEP_TIMEOUT });
  }
  const message = await text(page, "#execute-message");
  await shot(page, "performed");
  check(message.startsWith("done:"), `execution: ${message}`);
  check(presses >= 1, `Regrasp pressed ${presses} times`);
  const done = await page.locator("#perform-board g.operation.done").count();
  check(done === 20, `all ${done} operations are shown done`);
}

async function perform(browser) {
  const page = await openConsole(browser);
  for (const name of ["task_intake", "planner", "regrasp_planner", "bridge"]) {
    await serviceRunning(page, name, true);
  }
  console.log("ok: the page sees the suite running");
  await shot(page, "opened");
  await refusesBadInput(page);
  await drawsCircularCut(page);
  await confirms(page);
  await plans(page);
  await performs(page);
}

async function down(browser) {
  const page = await openConsole(browser);
  await serviceRunning(page, "task_intake", true);
  await serviceRunning(page, "planner", false);
  await serviceRunning(page, "bridge", false);
  await page.check('input[name="tool"][value="punch"]');
  await clickBoard(page, 0.05, 0.05);
  await waitText(page, "#summary", /^1 operations$/);
  await confirms(page);
  await waitText(page, "#plan-note", /planner .* is not running/);
  check(await page.locator("#plan-button").isDisabled(), "planning is off while the planner is down");
  await waitText(page, "#perform-note", /bridge .* is not running/);
  check(await page.locator("#execute").isDisabled(), "performing is off while the bridge is down");
  const refused = await page.evaluate(async () => (await fetch("/api/execute", { method: "POST", body: "{}" })).status);
  check(refused === 409, "the API refuses to execute without a plan");
  await shot(page, "planner-and-bridge-down");
  await editsModels(page);
}

/** Expert mode refuses a negative force and saves a valid model. */
async function editsModels(page) {
  await page.check("#expert");
  const fz = page.locator('#models tr[data-kind="cutting"] input[data-key="fz"]');
  await fz.fill("-5");
  await page.locator("#save-models").click();
  await waitText(page, "#models-message", /fz/);
  check(await page.locator("#models-message.error").count() === 1, "a negative fz is refused");
  await fz.fill("50");
  await page.locator("#save-models").click();
  await waitText(page, "#models-message", /^saved/);
  const saved = await page.evaluate(async () => (await (await fetch("/api/models")).json())[0].fz);
  check(saved === 50, "the edited cutting model is saved");
  await shot(page, "expert-mode");
}

const browser = await chromium.launch({
  executablePath: CHROMIUM,
  headless: true,
  args: ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync"],
});
try {
  if (scenario === "perform") await perform(browser);
  else if (scenario === "down") await down(browser);
  else throw new Error(`unknown scenario ${scenario}`);
  console.log(`${scenario}: all checks passed`);
} catch (e) {
  const pages = browser.contexts().flatMap((c) => c.pages());
  if (pages.length) await shot(pages[pages.length - 1], "failure").catch(() => {});
  console.error(`${scenario}: ${e.stack || e}`);
  process.exitCode = 1;
} finally {
  await browser.close();
}
