id: syn-2699
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.16149341510835888, volume: 0.1070431608331544, height: 0.6292020373514432}
- {id: 1, label: HEAD, length: 0.07932917600027725, volume: 0.10715052608975736, height: 0.7787134502923978}
- {id: 2, label: LOWBODY, length: 0.0758483989690298, volume: 0.1818767446854198,
  height: 0.5942982456140351}
- {id: 3, label: BODY, length: 0.013509134482995693, volume: 0.010199699377281513,
  height: 0.6865497076023391}
- {id: 4, label: LEG_B, length: 0.2364486854117111, volume: 0.25144943096414, height: 0.35295055821371607}
- {id: 5, label: ARM_A, length: 0.16476448939475719, volume: 0.08471118745973803,
  height: 0.8525105868118573}
- {id: 6, label: LEG_A, length: 0.26860670063287007, volume: 0.25756925059050895,
  height: 0.23866146848602984}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 6]
