id: syn-0934
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: head_on_shoulder_l~1-0
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: head_on_shoulder
  seed: 1
  index: 0
  pose: head_on_shoulder_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1523926584545091, volume: 0.11059332612132813, height: 0.7160888888888888}
- {id: 1, label: LEG_B, length: 0.2480088966228174, volume: 0.20321211616876095, height: 0.24385185185185176}
- {id: 2, label: LEG_A, length: 0.23221210491259522, volume: 0.19938420570857954,
  height: 0.26317460317460306}
- {id: 3, label: LOWBODY, length: 0.09450335650041679, volume: 0.268453024881418,
  height: 0.6471604938271605}
- {id: 4, label: BODY, length: 0.03737725933919324, volume: 0.050761421319796954,
  height: 0.8074074074074074}
- {id: 5, label: HEAD, length: 0.047570090034061256, volume: 0.10193891986352667,
  height: 0.9061728395061729}
- {id: 6, label: ARM_A, length: 0.18793563413640696, volume: 0.06565698593658983,
  height: 0.9551254480286738}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
