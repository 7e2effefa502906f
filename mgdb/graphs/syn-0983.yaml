id: syn-0983
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+t_pose
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.1538245480432879, volume: 0.10051255320997307, height: 0.8388310185185186}
- {id: 1, label: LEG_B, length: 0.21636622418378018, volume: 0.24011814785857005,
  height: 0.2602657004830917}
- {id: 2, label: BODY, length: 0.08247596731845046, volume: 0.0377030666319173, height: 0.7427983539094651}
- {id: 3, label: LOWBODY, length: 0.06290740894085037, volume: 0.16080271045087308,
  height: 0.66820987654321}
- {id: 4, label: HEAD, length: 0.11702602416362506, volume: 0.13326383459299798, height: 0.9245014245014245}
- {id: 5, label: LEG_A, length: 0.21357527930671807, volume: 0.22917209625575538,
  height: 0.2602657004830917}
- {id: 6, label: ARM_A, length: 0.15382454804328785, volume: 0.09842759099991312,
  height: 0.8388310185185186}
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
