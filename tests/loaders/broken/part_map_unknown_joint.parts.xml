<parts robot="r">
  <part name="arm">
    <motor name="shoulder" joint="shoulder"/>
    <motor name="elbow" joint="elbow"/>
  </part>
</parts>
