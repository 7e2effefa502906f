id: syn-1004
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.17709776314874773, volume: 0.09750687605358886,
  height: 0.873054873054873}
- {id: 1, label: LEG_B, length: 0.2064121540518858, volume: 0.23520539437494456, height: 0.4104104104104105}
- {id: 2, label: BODY, length: 0.0596564400375925, volume: 0.03398101321976754, height: 0.7671517671517672}
- {id: 3, label: LOWBODY, length: 0.06730370588453016, volume: 0.15668529855381066,
  height: 0.6692406692406692}
- {id: 4, label: HEAD, length: 0.08508559329919635, volume: 0.12616449294649987, height: 0.8910969793322733}
- {id: 5, label: LEG_A, length: 0.2260152936983999, volume: 0.2551681306006566, height: 0.27187187187187173}
- {id: 6, label: ARM_A, length: 0.17842904987964756, volume: 0.09528879425073196,
  height: 0.8714168714168715}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
