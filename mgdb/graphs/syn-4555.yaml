id: syn-4555
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_06:195
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_06.bvh
  frame: 195
nodes:
- {id: 0, label: ARM_A, length: 0.1778387083912167, volume: 0.09594095940959409, height: 0.5896739130434784}
- {id: 1, label: HEAD_BODY_ARMS, length: 0.15702983021509842, volume: 0.30047443331576174,
  height: 0.859375}
- {id: 2, label: BODY, length: 0.07383525894155256, volume: 0.1185204709189949, height: 0.6550925925925926}
- {id: 3, label: LEG_B, length: 0.2830438216509118, volume: 0.21876647337901953, height: 0.2817841880341879}
- {id: 4, label: LEG_A, length: 0.30825238080122047, volume: 0.26629766297662977,
  height: 0.28258547008546997}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
