id: syn-2222
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+t_pose
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.14733230950764364, volume: 0.10302540754883242,
  height: 0.6861471861471861}
- {id: 1, label: LEG_B, length: 0.2490274734519476, volume: 0.2260243794977236, height: 0.2683982683982684}
- {id: 2, label: BODY, length: 0.07511130554481907, volume: 0.16999559406667644, height: 0.6632034632034631}
- {id: 3, label: HEAD_UPARM, length: 0.10247507033135847, volume: 0.1509032163313262,
  height: 0.894736842105263}
- {id: 4, label: LEG_A, length: 0.2490274734519476, volume: 0.2426934939051256, height: 0.2683982683982684}
- {id: 5, label: ARM_A, length: 0.17702636771228364, volume: 0.10735790865031576,
  height: 0.6774193548387096}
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
