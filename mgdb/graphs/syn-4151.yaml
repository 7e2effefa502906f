id: syn-4151
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:330
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 330
nodes:
- {id: 0, label: ARM_B, length: 0.16941361972870522, volume: 0.0947104603614299, height: 0.7443181818181818}
- {id: 1, label: BODY, length: 0.012294723095946487, volume: 0.010156971375807941,
  height: 0.7125}
- {id: 2, label: HEAD, length: 0.08777151713660857, volume: 0.11911357340720222, height: 0.81875}
- {id: 3, label: LEG_B, length: 0.21710091208252025, volume: 0.17992349294288354,
  height: 0.20224358974358972}
- {id: 4, label: LOWBODY, length: 0.11301469829747421, volume: 0.30906212900672736,
  height: 0.5687500000000001}
- {id: 5, label: ARM_A, length: 0.19538148523715917, volume: 0.111199050257222, height: 0.8621093750000001}
- {id: 6, label: LEG_A, length: 0.2050230444215861, volume: 0.1758343226487271, height: 0.22916666666666663}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
