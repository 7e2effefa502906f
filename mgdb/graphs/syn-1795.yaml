id: syn-1795
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: rest+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.15609510565671195, volume: 0.10611545056201181,
  height: 0.7594805194805194}
- {id: 1, label: LEG_B, length: 0.23497721857058726, volume: 0.23661649838064394,
  height: 0.4008451865594723}
- {id: 2, label: BODY, length: 0.08169377716324333, volume: 0.188512097542389, height: 0.6820887445887445}
- {id: 3, label: HEAD, length: 0.07840594718516244, volume: 0.11802248047247095, height: 0.9017857142857142}
- {id: 4, label: LEG_A, length: 0.25137505338806604, volume: 0.24718994094113164,
  height: 0.25748917748917755}
- {id: 5, label: ARM_A, length: 0.17443234610866515, volume: 0.10297199466565059,
  height: 0.7521244187910854}
- {id: 6, label: UNLABELED, length: 0.023020551927563714, volume: 0.0005715374357020385,
  height: 0.6244588744588743}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [5, 6]
