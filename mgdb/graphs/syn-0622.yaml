id: syn-0622
topology: ARM+BODY+BODY_LEGS+HEAD+LEG/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_A, length: 0.2493230335731439, volume: 0.16532345894140713, height: 0.7217465753424658}
- {id: 1, label: BODY, length: 0.017989382719307796, volume: 0.01546504029623176,
  height: 0.7945205479452054}
- {id: 2, label: HEAD, length: 0.09425782483819808, volume: 0.10705728599433675, height: 0.904109589041096}
- {id: 3, label: LOWBODY, length: 0.10091894144615786, volume: 0.15541276410368113,
  height: 0.6704270749395649}
- {id: 4, label: BODY_LEGS, length: 0.27038068822092787, volume: 0.3682204312785886,
  height: 0.2547292889758643}
- {id: 5, label: LEG_A, length: 0.26713012920226453, volume: 0.18852101938575475,
  height: 0.724818694601128}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [4, 5]
