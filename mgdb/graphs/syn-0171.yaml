id: syn-0171
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.1790074908225197, volume: 0.10594766058683583, height: 0.6219066937119675}
- {id: 1, label: HEAD, length: 0.07540399153382746, volume: 0.10467882632831085, height: 0.7815126050420169}
- {id: 2, label: BODY, length: 0.09824345708269441, volume: 0.22347343378271212, height: 0.5889273356401384}
- {id: 3, label: ARM_A, length: 0.16284223762576602, volume: 0.09199048374306106,
  height: 0.8470588235294118}
- {id: 4, label: LEG_B, length: 0.234401130635555, volume: 0.24203013481363994, height: 0.35716440422322787}
- {id: 5, label: LEG_A, length: 0.2501016922996374, volume: 0.2318794607454401, height: 0.23660130718954245}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
