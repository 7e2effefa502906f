id: syn-0110
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: variant
  name: full~1-0
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: full
  seed: 1
  index: 0
  pose: full
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.16366221302547762, volume: 0.10600179157957598,
  height: 0.7658475783475784}
- {id: 1, label: LOWBODY, length: 0.07266157765617973, volume: 0.17482830695730067,
  height: 0.673941798941799}
- {id: 2, label: BODY, length: 0.025109091499659782, volume: 0.02239474469991042,
  height: 0.7974537037037036}
- {id: 3, label: LEG_B, length: 0.21557630859300247, volume: 0.1825918184532696, height: 0.2250712250712251}
- {id: 4, label: LOWBODY, length: 0.03390864227057098, volume: 0.10002985965959987,
  height: 0.5291005291005291}
- {id: 5, label: HEAD, length: 0.0774432514958725, volume: 0.11063003881755747, height: 0.9097222222222223}
- {id: 6, label: LEG_A, length: 0.21405582186911445, volume: 0.1764705882352941, height: 0.21875}
- {id: 7, label: ARM_A, length: 0.0710497257591814, volume: 0.06345177664974619, height: 0.7491582491582492}
- {id: 8, label: LOWBODY, length: 0.046686619256133634, volume: 0.05210510600179158,
  height: 0.6250000000000001}
- {id: 9, label: LOWARM_A, length: 0.07984674857480745, volume: 0.011495968945954015,
  height: 0.5697530864197532}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 8]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 6]
- [4, 6]
- [4, 8]
- [5, 7]
- [7, 8]
- [7, 9]
- [8, 9]
