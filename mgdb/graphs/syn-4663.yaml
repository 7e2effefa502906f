id: syn-4663
topology: ARM_C+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:645
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 645
nodes:
- {id: 0, label: ARM_C, length: 0.10085254348880193, volume: 0.11352792590513612,
  height: 0.6941056910569107}
- {id: 1, label: BODY_LEGS, length: 0.16943124499247844, volume: 0.290134717934325,
  height: 0.6158536585365854}
- {id: 2, label: HEAD_UPARM, length: 0.15744679873295309, volume: 0.26985686219477967,
  height: 0.8780487804878049}
- {id: 3, label: LEG_A, length: 0.29437499600887596, volume: 0.15934605669379737,
  height: 0.2378048780487805}
- {id: 4, label: LEG_B, length: 0.2778944167768906, volume: 0.16713443727196184, height: 0.26219512195121947}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
