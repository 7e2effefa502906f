id: syn-1605
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+lunge_l+kick_r+walk_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: lunge_l
  left_arm_pose: kick_r
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.18559002723225584, volume: 0.09311632870864463,
  height: 0.6461267605633803}
- {id: 1, label: BODY, length: 0.07820662037285228, volume: 0.21531483457844183, height: 0.6346313173156586}
- {id: 2, label: HEAD, length: 0.08320012386742763, volume: 0.11152614727854857, height: 0.8864954432477217}
- {id: 3, label: LEG_B, length: 0.2470385211210872, volume: 0.2479989327641409, height: 0.25960307298335467}
- {id: 4, label: ARM_A, length: 0.1757445905843109, volume: 0.1008537886872999, height: 0.7725138711054204}
- {id: 5, label: LEG_A, length: 0.23022011682206622, volume: 0.23118996798292424,
  height: 0.2813625941696692}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
