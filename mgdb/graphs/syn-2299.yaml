id: syn-2299
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.1874503702153739, volume: 0.16992245750074558, height: 0.7261278195488722}
- {id: 1, label: LEG_B, length: 0.2282750210087732, volume: 0.19355800775424992, height: 0.27646878824969395}
- {id: 2, label: HEAD, length: 0.0786162644616324, volume: 0.12205487623024157, height: 0.8939628482972135}
- {id: 3, label: BODY, length: 0.07704888466722298, volume: 0.14181330152102595, height: 0.6648848684210527}
- {id: 4, label: LOWBODY, length: 0.014376497416391198, volume: 0.01588130032806442,
  height: 0.5533625730994152}
- {id: 5, label: ARM_A, length: 0.18928989896715734, volume: 0.16544885177453028,
  height: 0.7265664160401003}
- {id: 6, label: LEG_A, length: 0.22494306326344896, volume: 0.19132120489114227,
  height: 0.25458089668615974}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
