<!-- The robot hears: the microphone plays scheduled utterances into /audio/in and the speech
     plugin recognises them with a trained model (from speech_train or speech_eval), publishing
     /speech/pb and /speech/word.
       cubsim run worlds/speech_listen.world.xml --duration 4
           --set speech.model=models/words.speech-model
           --set "microphone.say=1.0|en-029+f1|table"
     or, with no audio file, the shipped commands model and a spoken command:
       cubsim run worlds/speech_listen.world.xml --duration 5
           --set speech.model=models/commands.speech-model
           --set "microphone.say=1.0|en-gb+m3|drop blue cube into basket" -->
<world name="speech_listen" seed="1" gravity="0 0 -9.81" ground="true">
  <physics plugin="physics_ode" step="0.01"/>
  <plugins>
    <plugin name="microphone" rate="50">
      <param name="utterances" value=""/>
    </plugin>
    <plugin name="speech" rate="50">
      <param name="model" value="models/words.speech-model"/>
    </plugin>
  </plugins>
</world>
