id: syn-3179
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+lunge_l+walk_r+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: lunge_l
  left_arm_pose: walk_r
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.1724330384244887, volume: 0.10317102494740005, height: 0.7334152334152333}
- {id: 1, label: LOWBODY, length: 0.04583706933011397, volume: 0.10317102494740005,
  height: 0.6085176085176085}
- {id: 2, label: BODY, length: 0.028813696715170867, volume: 0.03531710249474, height: 0.7237237237237237}
- {id: 3, label: LEG_B, length: 0.24834942335916801, volume: 0.2666816952209197, height: 0.26556991774383076}
- {id: 4, label: HEAD, length: 0.0751311244140076, volume: 0.1234595731890592, height: 0.8910969793322733}
- {id: 5, label: LOWBODY, length: 0.058851544259084225, volume: 0.04433423504658852,
  height: 0.6783033033033032}
- {id: 6, label: LEG_A, length: 0.21397185470256758, volume: 0.22730688307784788,
  height: 0.2669669669669671}
- {id: 7, label: ARM_A, length: 0.06668112312505077, volume: 0.08145476405169821,
  height: 0.7619542619542619}
- {id: 8, label: LOWARM_A, length: 0.08993112567034825, volume: 0.015103697024346257,
  height: 0.5860597439544808}
edges:
- [0, 2]
- [0, 4]
- [0, 7]
- [1, 2]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 4]
- [2, 5]
- [2, 7]
- [3, 6]
- [4, 7]
- [5, 7]
- [5, 8]
- [7, 8]
