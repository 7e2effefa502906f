id: syn-0154
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+t_pose
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.18859108145956957, volume: 0.09432739059967583,
  height: 0.8494969818913483}
- {id: 1, label: LEG_B, length: 0.24095224793167277, volume: 0.25899513776337113,
  height: 0.2706023374288282}
- {id: 2, label: HEAD, length: 0.07555360413963322, volume: 0.11977309562398701, height: 0.9004694835680751}
- {id: 3, label: BODY, length: 0.06844799578890372, volume: 0.18881685575364665, height: 0.6841046277665997}
- {id: 4, label: LEG_A, length: 0.24135882490417485, volume: 0.24554294975688815,
  height: 0.2706023374288282}
- {id: 5, label: ARM_A, length: 0.18509624577604583, volume: 0.0925445705024311, height: 0.8490945674044268}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
