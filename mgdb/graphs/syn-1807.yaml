id: syn-1807
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.17305841075302936, volume: 0.10779357054278356,
  height: 0.6035460992907802}
- {id: 1, label: LEG_B, length: 0.23092046107605615, volume: 0.2359057521701803, height: 0.32809861533265783}
- {id: 2, label: BODY, length: 0.08039133086650448, volume: 0.18754173423638273, height: 0.558732269503546}
- {id: 3, label: HEAD, length: 0.07355303652624305, volume: 0.11752360965372509, height: 0.7386968085106383}
- {id: 4, label: LEG_A, length: 0.24763983125346892, volume: 0.24687589430506537,
  height: 0.21544362425821392}
- {id: 5, label: ARM_A, length: 0.19443692952469796, volume: 0.10435943909186302,
  height: 0.8241725768321513}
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
