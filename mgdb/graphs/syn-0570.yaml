id: syn-0570
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.17471570306676276, volume: 0.10031883397859259,
  height: 0.8708414872798436}
- {id: 1, label: LEG_B, length: 0.27396650963804875, volume: 0.26622637212480077,
  height: 0.26997716894977175}
- {id: 2, label: BODY, length: 0.07173358021148407, volume: 0.1663630152584833, height: 0.6790606653620351}
- {id: 3, label: HEAD, length: 0.08350078113302924, volume: 0.12035982691869736, height: 0.896404109589041}
- {id: 4, label: LEG_A, length: 0.22517706371711954, volume: 0.24664085629697113,
  height: 0.4537671232876712}
- {id: 5, label: ARM_A, length: 0.17090636223355574, volume: 0.10009109542245503,
  height: 0.8703522504892368}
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
