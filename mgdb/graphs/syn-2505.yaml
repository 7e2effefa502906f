id: syn-2505
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+lunge_l+hands_on_head+walk_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: lunge_l
  left_arm_pose: hands_on_head
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.12930067291538352, volume: 0.10544369873228933,
  height: 0.6648809523809524}
- {id: 1, label: LEG_B, length: 0.20966880796289747, volume: 0.23601789709172258,
  height: 0.2648148148148148}
- {id: 2, label: LOWARM_A, length: 0.09735427350239631, volume: 0.05786726323639074,
  height: 0.9661654135338344}
- {id: 3, label: UNLABELED, length: 0.013207225305336467, volume: 0.0029082774049217,
  height: 0.7285714285714286}
- {id: 4, label: BODY, length: 0.0774014088855629, volume: 0.1826249067859806, height: 0.606547619047619}
- {id: 5, label: HEAD, length: 0.07994930008933167, volume: 0.074496644295302, height: 0.85}
- {id: 6, label: HEAD, length: 0.08015871756842277, volume: 0.02005965697240865, height: 0.9219047619047618}
- {id: 7, label: ARM_A, length: 0.09264572316132509, volume: 0.09403430275913496,
  height: 0.8098214285714285}
- {id: 8, label: LEG_A, length: 0.2203138706093438, volume: 0.22654735272184934, height: 0.25272938443670145}
edges:
- [0, 3]
- [0, 5]
- [1, 4]
- [1, 8]
- [2, 5]
- [2, 6]
- [2, 7]
- [3, 4]
- [3, 5]
- [3, 7]
- [4, 7]
- [4, 8]
- [5, 6]
- [6, 7]
