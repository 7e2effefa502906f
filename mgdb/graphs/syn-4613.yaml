id: syn-4613
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:465
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 465
nodes:
- {id: 0, label: LOWBODY, length: 0.07316158446626937, volume: 0.21429094370012444,
  height: 0.690802348336595}
- {id: 1, label: LEG_A, length: 0.10544987689650855, volume: 0.05791053517827074,
  height: 0.13242009132420093}
- {id: 2, label: LEG_B, length: 0.09770322315105157, volume: 0.15740537374624788,
  height: 0.44520547945205474}
- {id: 3, label: UNLABELED, length: 0.04040815024809661, volume: 0.009517534226517315,
  height: 0.2663622526636225}
- {id: 4, label: LEG_A, length: 0.1527225371906312, volume: 0.1815652683212534, height: 0.4529995276334435}
- {id: 5, label: LEG_B, length: 0.01960965347550656, volume: 0.010103228640456841,
  height: 0.2520547945205479}
- {id: 6, label: BODY, length: 0.011768335409382458, volume: 0.0116406764770481, height: 0.7808219178082191}
- {id: 7, label: ARM_A, length: 0.194493416151619, volume: 0.12277619152207336, height: 0.7386445565969723}
- {id: 8, label: HEAD, length: 0.09377347920265917, volume: 0.12709568782487737, height: 0.8904109589041096}
- {id: 9, label: ARM_B, length: 0.09104802177687692, volume: 0.08624350245259536,
  height: 0.8049959709911364}
- {id: 10, label: LOWARM_A, length: 0.09632505121263378, volume: 0.019254703858261953,
  height: 0.6054794520547946}
- {id: 11, label: UNLABELED, length: 0.023536670818764822, volume: 0.0021963540522732263,
  height: 0.7315068493150684}
edges:
- [0, 2]
- [0, 4]
- [0, 6]
- [0, 7]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [4, 5]
- [6, 7]
- [6, 8]
- [6, 9]
- [8, 9]
- [9, 10]
- [9, 11]
- [10, 11]
