id: syn-3313
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: t_pose~1-0
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: t_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.038013652511192215, volume: 0.0017074211842185501,
  height: 0.8317307692307692}
- {id: 1, label: ARM_B, length: 0.17242350789064392, volume: 0.10360387828526131,
  height: 0.8678678678678678}
- {id: 2, label: LEG_B, length: 0.22631177989815707, volume: 0.23214830172571502,
  height: 0.2949667616334283}
- {id: 3, label: BODY, length: 0.08232629537302454, volume: 0.20452466613817918, height: 0.6923076923076923}
- {id: 4, label: LEG_A, length: 0.21656082791491124, volume: 0.23312397097383988,
  height: 0.26649572649572645}
- {id: 5, label: UNLABELED, length: 0.012128562988106353, volume: 0.008110250625038114,
  height: 0.8190883190883191}
- {id: 6, label: HEAD, length: 0.06265185246927288, volume: 0.11811695835111899, height: 0.9166666666666667}
- {id: 7, label: ARM_A, length: 0.18958352095469178, volume: 0.09866455271662908,
  height: 0.894551282051282}
edges:
- [0, 1]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [5, 6]
- [5, 7]
- [6, 7]
