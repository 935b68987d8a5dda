<!-- Speech experiment (thesis section 6.4.1): train FFT -> SOM -> RNNPB on some voices of a
     corpus and test only on voices never used in training. Make the corpus first, e.g.
       build/bin/speech_corpus --out corpus/words --vocabulary words
     then
       cubsim run worlds/speech_eval.world.xml --set speech_eval.corpus=corpus/words
           --set speech_eval.vocabulary=words --report r.json
     The plugin does the whole experiment when the run starts, writes speech_<vocabulary>.png
     and the trained model into the output folder, reports metrics.speech_eval and ends.
     To measure a shipped model on the held-out voices instead of training one:
       cubsim run worlds/speech_eval.world.xml --set speech_eval.corpus=corpus/phrases
           --set speech_eval.vocabulary=phrases
           --set speech_eval.model=models/phrases.speech-model --report r.json -->
<world name="speech_eval" seed="1" gravity="0 0 -9.81" ground="true">
  <physics plugin="physics_ode" step="0.01"/>
  <plugins>
    <plugin name="speech_eval" rate="100">
      <param name="corpus" value="../corpus/words"/>
      <param name="vocabulary" value="words"/>
    </plugin>
  </plugins>
</world>
