id: syn-0073
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_l~1-2
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 2
  pose: arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.18012747478694463, volume: 0.10625388923459864,
  height: 0.7395629484670582}
- {id: 1, label: LEG_B, length: 0.24570177703763232, volume: 0.21313005600497822,
  height: 0.2627092846270927}
- {id: 2, label: LOWBODY, length: 0.10194071175618444, volume: 0.2369321717485999,
  height: 0.678589548452562}
- {id: 3, label: HEAD, length: 0.07134080351895214, volume: 0.10547604231487244, height: 0.9178082191780821}
- {id: 4, label: LEG_A, length: 0.2461536015641316, volume: 0.24642190416925952, height: 0.28706240487062407}
- {id: 5, label: BODY, length: 0.013528147394183756, volume: 0.024579962663347853,
  height: 0.8203957382039574}
- {id: 6, label: ARM_A, length: 0.14120748394197102, volume: 0.0672059738643435, height: 0.7593805836807622}
edges:
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 4]
- [2, 5]
- [3, 5]
- [3, 6]
- [5, 6]
