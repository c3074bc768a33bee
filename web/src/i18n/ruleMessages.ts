// The Spanish of the scenario's other rules (issue 17, item 2): each code the server gives
// (docs/web.md, "Message codes") worded from its params and the form's labels. English keeps the
// server's own sentence (`msg`, the command line's), which names the scenario's fields as the
// YAML does; these codes have no English template of their own.

import type { Lang } from "./index";
import { localeOf } from "../model/format";

type Params = Record<string, unknown>;
/** `name(path)`: the form's label of a field beside this one, or the path */
type Words = (p: Params, name: (path: string) => string, n: (x: unknown) => string) => string;

const ES: Record<string, Words> = {
  invalid: () => "no es válido",
  not_a_boolean: () => "debe ser verdadero o falso",
  not_a_date: () => "debe ser una fecha y hora ISO 8601 (2026-01-01T00:00:00Z)",
  not_a_string: () => "debe ser un texto",
  not_a_list: () => "debe ser una lista",
  not_a_mapping: () => "debe ser un conjunto de campos (clave: valor)",
  vector3: () => "debe ser una lista de 3 números [x, y, z]",
  too_few_items: (p, _, n) => `debe tener al menos ${n(p.min)} elementos`,
  too_many_items: (p, _, n) => `debe tener como máximo ${n(p.max)} elementos`,
  text_too_long: (p, _, n) => `debe tener como máximo ${n(p.max)} caracteres`,
  one_of: (p) => `debe ser uno de ${String(p.expected ?? "")}`,
  bad_quantity: () => "no es una cantidad válida para este campo (revise la unidad)",
  // the spacecraft and its thrusters
  inertia_shape: () => "debe ser una matriz 3×3, o la diagonal [Ixx, Iyy, Izz]",
  inertia_too_large: (p, _, n) => `las componentes deben ser como máximo ${n(p.limit)} kg·m²: revise las unidades`,
  inertia_too_small: (p, _, n) => `el menor momento principal está por debajo de ${n(p.limit)} kg·m²: revise las unidades`,
  inertia_not_symmetric: () => "debe ser simétrica y no nula",
  inertia_not_positive: () => "debe ser definida positiva (todos los momentos principales mayores que 0)",
  inertia_triangle: () => "los momentos principales deben cumplir la desigualdad triangular (I1 + I2 ≥ I3): ningún sólido rígido los tiene",
  inertia_ill_conditioned: () => "la inercia está mal condicionada: ningún sólido rígido es tan delgado",
  box_inertia: () => "las aristas y la masa dan una inercia de caja imposible",
  zero_vector: () => "no debe ser el vector nulo",
  component_too_large: (p, _, n) => `cada componente debe ser como máximo ${n(p.limit)} en valor absoluto`,
  fractions_sum: () => "la fracción especular más la difusa debe ser como máximo 1",
  layout_or_custom: () => "indique una disposición (con su empuje e Isp) o una lista propia de propulsores, no ambas",
  duplicate_id: (p) => `el número ${String(p.id)} está repetido`,
  no_such_thruster: (p) => `el propulsor ${String(p.thruster)} no existe en esta disposición`,
  thruster_twice: (p) => `el propulsor ${String(p.thruster)} aparece dos veces`,
  listed_twice: () => "no debe nombrar dos veces el mismo cuerpo",
  // the firings
  firing_after_end: (p, name, n) =>
    `empieza al final de la simulación o después (${name("duration_s")}: ${n(p.duration_s)} s); un encendido debe empezar al menos ${n(p.min_s)} s antes`,
  propellant: (p, _, n) =>
    `quemaría ${n(p.propellant_kg)} kg de combustible y dejaría menos de ${n(p.min_kg)} kg de masa: acorte los encendidos o suba el Isp`,
  longer_than_period: (p, _, n) => `es más largo que el periodo de control (${n(p.period_s)} s)`,
  // the orbit
  one_orbit: () => "indique exactamente una forma de órbita: circular, kepleriana, vector de estado o TLE",
  epoch_range: () => "la época está fuera de los años que impulso admite",
  periapsis_below_surface: () => "el periapsis queda por debajo de la superficie de la Tierra",
  beyond_hill_sphere: () => "queda más allá de la esfera de Hill de la Tierra, donde manda el Sol",
  below_surface: () => "queda por debajo de la superficie de la Tierra",
  too_fast: () => "la velocidad es demasiadas veces la de escape a ese radio",
  velocity_parallel: () => "no debe ser nula ni paralela a la posición (no hay plano de la órbita)",
  tle_invalid: () => "el TLE no es válido",
  tle_lines: () => "debe ser las dos líneas de un TLE",
  tle_length: (p, _, n) => `debe tener ${n(p.length)} caracteres`,
  tle_line_number: (p) => `debe empezar por el número de línea ${String(p.number)} y un espacio`,
  tle_checksum: () => "la suma de control no cuadra: la línea está dañada",
  tle_satellites: () => "las dos líneas son de satélites distintos",
  tle_range: () => "un valor del TLE está fuera de su rango",
  sgp4_failed: () => "SGP4 no puede propagar este TLE hasta la época de la órbita",
  tle_age: () => "la época está lejos de la del TLE: el error de SGP4 crece kilómetros por día",
  // the models
  zonal_degree: () => "debe ser un entero de 2 a 6",
  gravity_choice: () => "debe ser masa puntual, zonales J2…J6 o el campo EGM2008 con su grado y orden",
  order_above_degree: (p, _, n) => `debe ser como máximo el grado (${n(p.degree)})`,
  shape_choice: () => "debe ser las caras del cuerpo o una esfera (cannonball) con su área",
  rk4_needs_step: () => "rk4 necesita su paso fijo",
  needs_nonlinear: () => "necesita el modelo de actitud acoplado (no lineal)",
  env_needs_attitude_model: () => "el entorno real necesita el modelo de actitud acoplado, o ninguno",
  facets_need_attitude: () => "las caras necesitan la actitud: sin modelo de actitud, use una esfera (cannonball)",
  panels_need_drag_or_srp: () => "los paneles solo actúan con la resistencia o la presión de radiación: active una",
  eop_span: () => "el fichero de orientación de la Tierra no cubre las fechas de la simulación",
  eop_predictions: () => "la simulación llega a las predicciones del fichero: UT1 − UTC y el polo son ahí previsiones",
  space_weather_file: () => "el fichero de clima espacial no sirve para las fechas de la simulación",
  file_unreadable: () => "no se puede leer el fichero",
  // control
  control_needs_attitude: () => "necesita la actitud: sin modelo de actitud solo se propaga la órbita",
  control_too_fast: () => "es demasiado rápido para la frecuencia de control: baje el ancho de banda o suba la frecuencia",
  not_controllable: (p) => `no puede dar par alrededor del eje ${String(p.axes ?? "")} del cuerpo: el control necesita par en ambos sentidos en cada eje`,
  gains_both: () => "las ganancias explícitas necesitan kp y kd",
  gains_either: () => "indique el ancho de banda y el amortiguamiento, o las ganancias, no ambos",
  below_field: (p, name) => `debe ser menor que «${name(String(p.other))}»`,
  mpc_modulation: () => "el control MPC planifica pulsos para el modulador del resto: PWPF dispararía otros",
  no_modes: () => "debe tener al menos un modo",
  mode_order: () => "no debe empezar antes que el modo anterior",
  // files and campaigns
  not_a_scenario: () => "no es un escenario",
  not_yaml: () => "no es YAML válido",
  not_json: () => "no es JSON válido",
  empty_file: () => "el fichero está vacío",
  no_such_file: () => "no existe el fichero",
  is_a_directory: () => "es una carpeta, no un fichero",
  ascending: () => "deben ir en orden creciente, cada instante una vez",
  path_not_text: () => "una ruta debe ser un texto como spacecraft.mass_kg",
  grid_values: (p, _, n) => `debe tener de 1 a ${n(p.max)} valores`,
  file_too_large: (p, _, n) => `el fichero pasa de ${n(p.limit_bytes)} bytes, más que cualquier escenario`,
  integer_too_long: (p, _, n) => `un entero de ${n(p.digits)} cifras está fuera de todo límite (como máximo ${n(p.max_digits)} cifras)`,
  not_scenario_data: () => "no es un dato de escenario (números, textos, listas, campos)",
  nested_too_deeply: () => "el fichero anida demasiados niveles",
  ramp_too_short: (p, _, n) => `es más corta de lo que la simulación resuelve: 0 (válvula instantánea) o al menos ${n(p.limit_s)} s`,
  igrf_years: (p, _, n) =>
    `sitúa la simulación (su mitad, año ${n(p.year)}) fuera de los años de IGRF-14, ${n(p.first)} a ${n(p.last)}: no hay campo magnético entonces`,
  not_utf8: (p, _, n) => `el texto no es UTF-8 (byte ${n(p.byte)})`,
  // the paths of a campaign's dispersions (campaign/paths.py, plan.py)
  path_unreadable: (p, _, n) => `no se puede leer la ruta en el carácter ${n(p.at)} («${String(p.rest ?? "")}»): se esperaba un nombre de campo`,
  path_no_field: (p, name) =>
    `«${p.path ? name(String(p.path)) : "el escenario"}» no tiene el campo «${String(p.field)}»` +
    (Array.isArray(p.fields) && p.fields.length ? ` (sus campos: ${(p.fields as string[]).join(", ")})` : ""),
  path_not_set: (p, name) => `«${name(String(p.path))}» no está en el escenario base: póngalo ahí para variar lo que tiene debajo`,
  path_not_a_list: (p, name) => `«${p.path ? name(String(p.path)) : "el escenario"}» no es una lista: no admite índice`,
  path_empty_list: (p, name) => `«${name(String(p.path))}» está vacío en el escenario base: [*] no nombra nada`,
  path_no_index: (p, name, n) => `«${name(String(p.path))}» tiene ${n(p.count)} elementos en el escenario base: no existe el índice ${n(p.index)}`,
  path_section: (p, name) => `«${name(String(p.path))}» es una sección, no un valor: nombre uno de sus campos`,
  path_null: (p, name) => `«${name(String(p.path))}» no tiene valor (null) en el escenario base: dele uno para variarlo`,
  path_integer: (p, name) => `«${name(String(p.path))}» es un entero: recorra sus valores con grid:, no con una distribución`,
  path_not_numbers: (p, name) => `«${name(String(p.path))}» no es una lista de números: nombre uno de sus elementos`,
  path_not_a_number: (p, name) => `«${name(String(p.path))}» no es un número: una distribución necesita un número (grid: admite cualquier valor)`,
  nothing_to_vary: () => "no hay nada que variar: indique vary: (distribuciones) o grid: (un barrido)",
  samples_missing: () => "¿cuántas muestras? indíquelas en el formulario o con samples: en el fichero",
  too_many_samples: (p, _, n) => `da ${n(p.samples)} muestras (puntos de la malla × muestras); como máximo ${n(p.limit)}`,
  cone_not_direction: () => "un cono sortea la dirección de un propulsor: úselo en thrusters.misalignment_deg",
  jitter_not_time: (p, name) => `el jitter desplaza un instante; «${name(String(p.path))}» no lo es`,
  percent_of_zero: (p, name) => `un porcentaje de «${name(String(p.path))}», que vale 0, no desvía nada: dé sigma en sus unidades`,
  truncate_window: (p, name, n) =>
    `[${n(p.low)}, ${n(p.high)}] contiene solo ${n(p.mass)} de la normal de «${name(String(p.path))}»: mueva la ventana sobre la media o use uniform`,
  thruster_index: () => "admite como mucho un índice, el número de un propulsor o [*]",
  no_thrusters: () => "no hay propulsores",
  thrust_distribution: () => "sortea un empuje (N): use normal o uniform",
  tilt_distribution: () => "sortea una dirección: use cone, normal (sigma en grados, por eje de inclinación) o uniform",
  tilt_sigma_only: () => "la inclinación de un propulsor solo admite sigma (grados)",
  tilt_bounds: () => "los límites del ángulo de inclinación deben estar entre 0 y 90°",
  not_a_column: (p) => `«${String(p.column)}» no es una columna de la serie temporal`,
  after_the_end: (p, name, n) => `${n(p.t_s)} s es después del final de la simulación (${name("duration_s")}: ${n(p.duration_s)} s)`,
  other_campaign: () => "la carpeta tiene otra campaña: reanúdela con los mismos datos",
  out_is_a_file: () => "es un fichero, no una carpeta",
  nothing_to_resume: () => "la carpeta no tiene ninguna campaña que reanudar",
  campaign_there: () => "la carpeta ya tiene una campaña: reanúdela o elija otra",
  // what the run will cost (engine/cost.py): refused only where it is certain
  thrust_accel: (p, _, n) =>
    `en t = ${n(p.t_s)} s los propulsores encendidos empujan el vehículo a ${n(p.accel_m_s2)} m/s² (empuje / masa); como máximo ${n(p.limit_m_s2)} m/s² (unos 10 g): baje el empuje o suba la masa`,
  delta_v: (p, _, n) =>
    `darían un Δv de ${n(p.delta_v_m_s)} m/s (el cuerpo no gira, así que el empuje mantiene su dirección); como máximo ${n(p.limit_m_s)} m/s: acorte los encendidos o baje el empuje`,
  max_step_steps: (p, _, n) => `da al menos ${n(p.steps)} pasos en la simulación; como máximo ${n(p.limit)}`,
  spin_steps: (p, _, n) =>
    `harían girar el vehículo hasta ${n(p.rate_rad_s)} rad/s (en t = ${n(p.t_s)} s): unos ${n(p.steps)} pasos, más del doble del límite del núcleo; acorte los encendidos o encienda propulsores opuestos a la vez`,
  spin_steps_duration: (p, _, n) =>
    `girar a ${n(p.rate_rad_s)} rad/s tanto tiempo necesita unos ${n(p.steps)} pasos, más del doble del límite del núcleo: acorte la simulación o baje la velocidad de giro`,
  rk4_steps: (p, _, n) => `rk4 daría ${n(p.steps)} pasos; como máximo ${n(p.limit)}`,
  rk4_unstable_orbit: (p, _, n) =>
    `debe ser como máximo ${n(p.limit_s)} s: en un paso más largo la órbita inicial gira más de 2√2 rad (gira a ${n(p.rate_rad_s)} rad/s), más allá de la estabilidad de rk4`,
  rk4_unstable_rotation: (p, _, n) =>
    `debe ser como máximo ${n(p.limit_s)} s: en t = ${n(p.t_s)} s el cuerpo gira a ${n(p.rate_rad_s)} rad/s, y en un paso más largo gira más allá de la estabilidad de rk4 (2√2 rad por paso), donde la simulación se detendría`,
  control_periods: (p, _, n) =>
    `da ${n(p.periods)} periodos de control (tiempo × frecuencia), cada uno al menos un paso: más que el límite del núcleo de ${n(p.limit)} pasos; acorte la simulación o baje la frecuencia`,
  // what the run itself found (impulso/results/run_warnings.py)
  fast_turn: (p, _, n) =>
    `desde t = ${n(p.t_s)} s el cuerpo gira a ${n(p.rate_rad_s)} rad/s, ${n(p.turn_rad)} rad por paso de ${n(p.step_s)} s: más de 1/100 de vuelta por paso, donde el error de actitud de rk4 crece con la quinta potencia del giro (se detiene pasados 2,83 rad por paso); un paso menor que ${n(p.fit_step_s)} s, o un método adaptativo, mantiene la actitud exacta`,
  // warnings of what it may cost (engine/cost.py): the run follows them
  rk4_coarse_orbit: (p, _, n) =>
    `cada paso recorre ${n(p.turn)} de vuelta de la órbita inicial (más de 1/100): el error de rk4 crece con la cuarta potencia; ${n(p.limit_s)} s o menos sigue la órbita`,
  rk4_coarse_rotation: (p, _, n) =>
    `en t = ${n(p.t_s)} s el cuerpo gira a ${n(p.rate_rad_s)} rad/s, ${n(p.turn)} de vuelta por paso (más de 1/100)`,
  rk4_spin_bound: (p, _, n) =>
    `los encendidos podrían hacer girar el cuerpo hasta ${n(p.rate_rad_s)} rad/s si ninguno deshiciera otro (una cota), ${n(p.turn)} de vuelta por paso: la simulación avisa si un paso gira el cuerpo más de 1/100 de vuelta, y se detiene más allá de la estabilidad de rk4`,
  spin_steps_bound: (p, _, n) =>
    `podrían hacer girar el vehículo hasta ${n(p.rate_rad_s)} rad/s si ninguno deshiciera otro (una cota): serían unos ${n(p.steps)} pasos; si la simulación llega al límite del núcleo (${n(p.limit)}) se detiene ahí, diciendo el instante`,
  delta_v_bound: (p, _, n) =>
    `podrían dar un Δv de hasta ${n(p.delta_v_m_s)} m/s (una cota del Δv neto): más de ${n(p.limit_m_s)} m/s, diez veces lo que ha dado cualquier nave`,
  control_segments_bound: (p, _, n) =>
    `da hasta ${n(p.segments)} tramos (cada periodo y cada cierre de válvula), cada uno al menos un paso: si la simulación llega al límite del núcleo (${n(p.limit)} pasos) se detiene ahí, diciendo el instante`,
};

export const SPANISH_CODES = Object.keys(ES);

/** the Spanish of an issue whose code is one of these; null otherwise (or in English) */
export function ruleText(code: string | undefined, params: Params, name: (path: string) => string, lang: Lang): string | null {
  const words = lang === "es" && code ? ES[code] : undefined;
  if (!words) return null;
  const n = (x: unknown) => new Intl.NumberFormat(localeOf(lang), { maximumSignificantDigits: 6 }).format(typeof x === "number" ? x : Number(x));
  return words(params, name, n);
}
