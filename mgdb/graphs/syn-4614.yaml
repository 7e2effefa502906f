id: syn-4614
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:645
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 645
nodes:
- {id: 0, label: LEG_A, length: 0.03480953027141093, volume: 0.020554909936083672,
  height: 0.029761904761904767}
- {id: 1, label: LEG_B, length: 0.1599116566599559, volume: 0.1245642068564788, height: 0.2988834422657952}
- {id: 2, label: BODY_LEGS, length: 0.11385184844641512, volume: 0.343622893666473,
  height: 0.6847643097643097}
- {id: 3, label: UNLABELED, length: 0.0385799322231463, volume: 0.008352701917489831,
  height: 0.11111111111111112}
- {id: 4, label: LEG_A, length: 0.15059661748256503, volume: 0.13698431144683323,
  height: 0.3470625798212005}
- {id: 5, label: LEG_B, length: 0.019092697421013948, volume: 0.010023242300987797,
  height: 0.15}
- {id: 6, label: BODY, length: 0.013697844508101084, volume: 0.014163277164439278,
  height: 0.8194444444444444}
- {id: 7, label: ARM_A, length: 0.2072490566674737, volume: 0.11388727484020918, height: 0.730263157894737}
- {id: 8, label: ARM_B, length: 0.17010975025020542, volume: 0.09870714700755374,
  height: 0.7403198653198653}
- {id: 9, label: HEAD, length: 0.09210106606971243, volume: 0.1291400348634515, height: 0.9125816993464052}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [2, 6]
- [2, 7]
- [3, 4]
- [3, 5]
- [4, 5]
- [6, 7]
- [6, 8]
- [6, 9]
- [8, 9]
