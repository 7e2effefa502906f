id: syn-0975
topology: ARM*2+BODY+HEAD_UPARM+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: knee_raised_r
nodes:
- {id: 0, label: LEG_B, length: 0.046513747967021825, volume: 0.011070749005362396,
  height: 0.5408622908622908}
- {id: 1, label: UNLABELED, length: 0.017340273509017557, volume: 0.0028541774779449925,
  height: 0.5624999999999999}
- {id: 2, label: ARM_B, length: 0.11618776423018574, volume: 0.09920428991523961,
  height: 0.6999762920815551}
- {id: 3, label: LOWARM_A, length: 0.03364120667541165, volume: 0.015222279882373294,
  height: 0.5801158301158301}
- {id: 4, label: LEG_A, length: 0.10204784233406135, volume: 0.0495588998443176, height: 0.3626126126126125}
- {id: 5, label: LEG_B, length: 0.027152482987422923, volume: 0.021103615291472068,
  height: 0.526126126126126}
- {id: 6, label: LEG_A, length: 0.06708963497948604, volume: 0.11676180591593154,
  height: 0.5592515592515592}
- {id: 7, label: LOWBODY, length: 0.05396575789824063, volume: 0.11909704203425016,
  height: 0.6629811629811629}
- {id: 8, label: LEG_A, length: 0.24662989615068737, volume: 0.2881854350458399, height: 0.29110360360360366}
- {id: 9, label: BODY, length: 0.014050243967441464, volume: 0.01392492648330739,
  height: 0.755255255255255}
- {id: 10, label: HEAD_UPARM, length: 0.09625434946704861, volume: 0.16363950873551292,
  height: 0.8851351351351352}
- {id: 11, label: ARM_A, length: 0.13738642546333119, volume: 0.09557170039785505,
  height: 0.7004504504504504}
- {id: 12, label: UNLABELED, length: 0.01941790807534608, volume: 0.0006919218128351497,
  height: 0.5337837837837838}
- {id: 13, label: UNLABELED, length: 0.022322466295297553, volume: 0.0031136481577581743,
  height: 0.5270270270270271}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 7]
- [2, 9]
- [3, 5]
- [3, 6]
- [4, 5]
- [5, 6]
- [6, 7]
- [6, 8]
- [7, 8]
- [7, 9]
- [9, 10]
- [9, 11]
- [10, 11]
- [11, 12]
- [11, 13]
- [12, 13]
