id: syn-4144
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:120
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 120
nodes:
- {id: 0, label: ARM_B, length: 0.18450445895293163, volume: 0.08681376411872867,
  height: 0.7849420849420848}
- {id: 1, label: BODY, length: 0.012034661112048303, volume: 0.014841082216968744,
  height: 0.7837837837837838}
- {id: 2, label: HEAD, length: 0.07751284000054891, volume: 0.11308116627265563, height: 0.8986486486486486}
- {id: 3, label: LOWBODY, length: 0.11569921212899692, volume: 0.32138166535329654,
  height: 0.6216216216216216}
- {id: 4, label: LEG_B, length: 0.21770591123020525, volume: 0.17218282111899136,
  height: 0.21486486486486486}
- {id: 5, label: ARM_A, length: 0.20638370734592196, volume: 0.1185973207249803, height: 0.8993993993993996}
- {id: 6, label: LEG_A, length: 0.18615920922934692, volume: 0.17310218019437879,
  height: 0.26167076167076164}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
