# Broken aircraft files for tests/test_broken_files.py: each case edits tests/conftest.py's MINI
# (replace -> with) and expects an issue with this code, on a line containing the needle.
- name: unknown key
  replace: 'geometry: {S: 300,'
  with: 'geometry: {Sref: 300, S: 300,'
  code: extra_forbidden
  needle: Sref
- name: unknown name
  replace: 'CY: "-0.9*beta'
  with: 'CY: "-0.9*betta'
  code: unknown_name
  needle: betta
- name: arity
  replace: CZa(alpha_deg) -
  with: CZa(alpha_deg, 1) -
  code: arity
  needle: CZa
- name: table shape
  replace: 'data: [0.77, 0.0, -0.77, -1.54, -2.2]'
  with: 'data: [0.77, 0.0, -0.77]'
  code: table_shape
  needle: data
- name: non-increasing breakpoints
  replace: '[-10, 0, 10, 20, 30]'
  with: '[-10, 0, 10, 10, 30]'
  code: breakpoints
  needle: values
- name: limits min > max
  replace: 'min: -25, max: 25'
  with: 'min: 25, max: -25'
  code: value_error
  needle: elevator
- name: negative inertia
  replace: 'Iy: 55814'
  with: 'Iy: -55814'
  code: greater_than
  needle: Iy
- name: negative mass
  replace: 'weight: 20500'
  with: 'weight: -1'
  code: greater_than
  needle: weight
- name: boolean for a number
  replace: 'S: 300'
  with: 'S: true'
  code: float_type
  needle: S
- name: string for a number
  replace: 'S: 300'
  with: 'S: ''300'''
  code: float_type
  needle: S
- name: infinite number
  replace: 'S: 300'
  with: 'S: .inf'
  code: finite_number
  needle: S
- name: missing csv
  replace: 'data: [0.77, 0.0, -0.77, -1.54, -2.2]'
  with: 'file: nothere.csv'
  code: missing_file
  needle: file
- name: cycle
  replace: 'CL: "-CZa(alpha_deg)"'
  with: "CL: \"-CZa(alpha_deg) + k2\"\n  k2: \"CL*2\""
  code: cycle
  needle: CL
- name: unknown source
  replace: 'source: test}

    mass'
  with: 'source: nobody}

    mass'
  code: unknown_source
  needle: source
- name: missing coefficient
  replace: '  Cn: "0.1*beta - 0.001*dr - 0.3*rhat"

    '
  with: ''
  code: coefficients
  needle: coefficients
- name: missing engine file
  replace: 'file: mini-engine.yaml'
  with: 'file: none.yaml'
  code: missing_file
  needle: file
- name: yaml syntax
  replace: 'controls:

    '
  with: "controls:\n  - [unclosed\n"
  code: yaml_syntax
  needle: ''
- name: duplicate name
  replace: 'variables:

    '
  with: "variables:\n  CZa: '1'\n"
  code: duplicate_name
  needle: CZa
- name: duplicate key
  replace: '  Cl: "-0.1'
  with: "  CY: \"0\"\n  Cl: \"-0.1"
  code: duplicate_key
  needle: CY
- name: unknown trim name
  replace: 'trim: {vt: 500, h: 10000}'
  with: 'trim: {vt: 500, h: 10000, free: [alpha, elevtor]}'
  code: unknown_name
  needle: elevtor
- name: three engines
  replace: '  - {name: main, file: mini-engine.yaml, scale: 1.0, throttle: throttle, state: power, source: test}

    '
  with: "  - {name: main, file: mini-engine.yaml, scale: 1.0, throttle: throttle, state: power, source: test}\n  - {name:\
    \ e2, file: mini-engine.yaml, scale: 1.0, throttle: throttle, state: power2, source: test}\n  - {name: e3, file: mini-engine.yaml,\
    \ scale: 1.0, throttle: throttle, state: power3, source: test}\n"
  code: engines
  needle: e3
