<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="pt_BR">
<context>
    <name>rehab::control</name>
    <message>
        <source>%1: bits must be between 1 and 32 (got %2).</source>
        <translation>%1: os bits devem estar entre 1 e 32 (recebido %2).</translation>
    </message>
    <message>
        <source>%1: the range must be finite with its upper end above its lower end (got %2 .. %3 V).</source>
        <translation>%1: a faixa deve ser finita, com o limite superior acima do inferior (recebido %2 .. %3 V).</translation>
    </message>
    <message>
        <source>Sampling time Ts must be a positive number of seconds (got %1).</source>
        <translation>O tempo de amostragem Ts deve ser um número positivo de segundos (recebido %1).</translation>
    </message>
    <message>
        <source>The real sampling period must be positive, or 0 for Ts (got %1).</source>
        <translation>O período de amostragem real deve ser positivo, ou 0 para usar Ts (recebido %1).</translation>
    </message>
    <message>
        <source>Duration must be a positive number of seconds (got %1).</source>
        <translation>A duração deve ser um número positivo de segundos (recebido %1).</translation>
    </message>
    <message>
        <source>Duration %1 s at a sampling period of %2 s needs more than 50 million samples; shorten the duration or lengthen Ts.</source>
        <translation>A duração de %1 s com período de amostragem de %2 s exige mais de 50 milhões de amostras; reduza a duração ou aumente Ts.</translation>
    </message>
    <message>
        <source>The setpoint must be a finite number (got %1).</source>
        <translation>A referência deve ser um número finito (recebido %1).</translation>
    </message>
    <message>
        <source>The gains Kp, Ki and Kd must be finite numbers.</source>
        <translation>Os ganhos Kp, Ki e Kd devem ser números finitos.</translation>
    </message>
    <message>
        <source>The actuator limits must have the maximum above the minimum.</source>
        <translation>Os limites do atuador devem ter o máximo acima do mínimo.</translation>
    </message>
    <message>
        <source>The output limit must have its maximum above its minimum.</source>
        <translation>O limite de saída deve ter o máximo acima do mínimo.</translation>
    </message>
    <message>
        <source>The anti-windup tracking time must be 0 (automatic) or a positive number of seconds.</source>
        <translation>O tempo de rastreamento do anti-windup deve ser 0 (automático) ou um número positivo de segundos.</translation>
    </message>
    <message>
        <source>A setpoint or plant-gain profile holds a value that is not a finite number.</source>
        <translation>Um perfil de referência ou de ganho da planta contém um valor que não é um número finito.</translation>
    </message>
    <message>
        <source>The characteristic polynomial is zero for every gain: check the numerator and denominator.</source>
        <translation>O polinômio característico é zero para qualquer ganho: verifique o numerador e o denominador.</translation>
    </message>
    <message>
        <source>The plant's denominator is zero: give its coefficients in descending powers of s.</source>
        <translation>O denominador da planta é zero: informe seus coeficientes em potências decrescentes de s.</translation>
    </message>
    <message>
        <source>The plant's numerator is zero: there is no loop to analyse.</source>
        <translation>O numerador da planta é zero: não há malha a analisar.</translation>
    </message>
    <message>
        <source>The plant is improper (numerator degree %1 above denominator degree %2): it cannot be realized.</source>
        <translation>A planta é imprópria (grau do numerador %1 acima do grau do denominador %2): ela não pode ser realizada.</translation>
    </message>
    <message>
        <source>The sampling time must be positive (or 0 for the continuous loop).</source>
        <translation>O tempo de amostragem deve ser positivo (ou 0 para a malha contínua).</translation>
    </message>
    <message>
        <source>The plant could not be discretized at Ts = %1 s.</source>
        <translation>Não foi possível discretizar a planta com Ts = %1 s.</translation>
    </message>
    <message>
        <source>The plant was prepared for another sampling time.</source>
        <translation>A planta foi preparada para outro tempo de amostragem.</translation>
    </message>
    <message>
        <source>Ki and Kd must be finite numbers.</source>
        <translation>Ki e Kd devem ser números finitos.</translation>
    </message>
    <message>
        <source>At Ts = %1 s this loop's characteristic polynomial is too ill-conditioned (all its roots crowd near z = 1): the exact Kp set and the roots disagree at Kp = %2. Use a longer Ts or a lower-order plant model.</source>
        <translation>Com Ts = %1 s o polinômio característico desta malha é mal condicionado demais (todas as raízes se acumulam perto de z = 1): o conjunto exato de Kp e as raízes discordam em Kp = %2. Use um Ts maior ou um modelo de planta de ordem menor.</translation>
    </message>
    <message>
        <source>The plant gain must be a non-zero number.</source>
        <translation>O ganho da planta deve ser um número diferente de zero.</translation>
    </message>
    <message>
        <source>The plant time constant must be positive.</source>
        <translation>A constante de tempo da planta deve ser positiva.</translation>
    </message>
    <message>
        <source>Pole placement needs a PI or PID controller (a P controller leaves a steady-state error).</source>
        <translation>A alocação de polos precisa de um controlador PI ou PID (um controlador P deixa erro de regime).</translation>
    </message>
    <message>
        <source>The damping must be positive (0.7 to 1 is usual).</source>
        <translation>O amortecimento deve ser positivo (0,7 a 1 é o usual).</translation>
    </message>
    <message>
        <source>Give a positive settling time or target bandwidth.</source>
        <translation>Informe um tempo de estabelecimento ou uma banda passante alvo positivos.</translation>
    </message>
    <message>
        <source>The sampling time of the digital loop must be positive.</source>
        <translation>O tempo de amostragem da malha digital deve ser positivo.</translation>
    </message>
    <message>
        <source>Kd = %1 makes 1 + K Kd / T non-positive: the loop cannot be placed; use a smaller |Kd|.</source>
        <translation>Kd = %1 torna 1 + K Kd / T não positivo: os polos da malha não podem ser alocados; use um |Kd| menor.</translation>
    </message>
    <message>
        <source>Kp came out negative (%1): the target is slower than the motor itself.</source>
        <translation>Kp saiu negativo (%1): o alvo é mais lento que o próprio motor.</translation>
    </message>
    <message>
        <source>wn Ts = %1 is large: the digital loop at Ts = %2 s will differ from the continuous design.</source>
        <translation>wn Ts = %1 é grande: a malha digital com Ts = %2 s será diferente do projeto contínuo.</translation>
    </message>
    <message>
        <source>The designed gains are not stable in the digital loop at Ts = %1 s: choose a slower target.</source>
        <translation>Os ganhos projetados não são estáveis na malha digital com Ts = %1 s: escolha um alvo mais lento.</translation>
    </message>
    <message>
        <source>The computation delay must be between 0 and %1 sampling periods (%2 s at Ts = %3 s; got %4 s).</source>
        <translation>O atraso de computação deve estar entre 0 e %1 períodos de amostragem (%2 s com Ts = %3 s; recebido %4 s).</translation>
    </message>
    <message>
        <source>The plant must be strictly proper and of order at most %1.</source>
        <translation>A planta deve ser estritamente própria e de ordem no máximo %1.</translation>
    </message>
    <message>
        <source>A varying computation delay needs 1 to %1 delay levels (got %2).</source>
        <translation>Um atraso de computação variável precisa de 1 a %1 níveis de atraso (recebido %2).</translation>
    </message>
    <message>
        <source>The plant cannot be realized in state space.</source>
        <translation>A planta não pode ser realizada em espaço de estados.</translation>
    </message>
    <message>
        <source>The delay levels must lie within one sampling period, from %1 to %2 s at Ts = %3 s (got %4 s).</source>
        <translation>Os níveis de atraso devem ficar dentro de um período de amostragem, de %1 a %2 s com Ts = %3 s (recebido %4 s).</translation>
    </message>
    <message>
        <source>The plant with its delay states is of order %1, more than %2.</source>
        <translation>A planta com os seus estados de atraso é de ordem %1, mais que %2.</translation>
    </message>
    <message>
        <source>The patient's loop</source>
        <translation>A malha do paciente</translation>
    </message>
    <message>
        <source>patient</source>
        <translation>paciente</translation>
    </message>
    <message>
        <source>the response</source>
        <translation>a resposta</translation>
    </message>
    <message>
        <source>Do not use them.</source>
        <translation>Não os use.</translation>
    </message>
    <message>
        <source>The left motor's speed loop</source>
        <translation>A malha de velocidade do motor esquerdo</translation>
    </message>
    <message>
        <source>motor</source>
        <translation>motor</translation>
    </message>
    <message>
        <source>the wheel speed</source>
        <translation>a velocidade da roda</translation>
    </message>
    <message>
        <source>Do not drive with them.</source>
        <translation>Não dirija com eles.</translation>
    </message>
    <message>
        <source>The right motor's speed loop</source>
        <translation>A malha de velocidade do motor direito</translation>
    </message>
    <message>
        <source>The speed loop</source>
        <translation>A malha de velocidade</translation>
    </message>
    <message>
        <source>%1 is unstable with these gains (closed-loop poles on or outside the unit circle: %2). %3</source>
        <translation>%1 é instável com estes ganhos (polos de malha fechada sobre ou fora do círculo unitário: %2). %3</translation>
    </message>
    <message>
        <source>%1: gain margin %2 dB (below %3 dB): a %4 whose gain is %5 times larger, or a %5 times larger Kp, makes the loop unstable.</source>
        <translation>%1: margem de ganho de %2 dB (abaixo de %3 dB): um %4 com ganho %5 vezes maior, ou um Kp %5 vezes maior, torna a malha instável.</translation>
    </message>
    <message>
        <source>%1: phase margin %2 deg (below %3 deg): %4 oscillates, and little extra delay makes the loop unstable.</source>
        <translation>%1: margem de fase de %2 graus (abaixo de %3 graus): %4 oscila, e pouco atraso a mais torna a malha instável.</translation>
    </message>
    <message>
        <source>%1: sensitivity peak %2 (above %3): disturbances near %4 rad/s are amplified and the loop is close to unstable.</source>
        <translation>%1: pico de sensibilidade %2 (acima de %3): perturbações perto de %4 rad/s são amplificadas e a malha está perto da instabilidade.</translation>
    </message>
    <message>
        <source>The plant input map's gain must be a finite number of 0 or more (got %1).</source>
        <translation>O ganho do mapa de entrada da planta deve ser um número finito de 0 ou mais (recebido %1).</translation>
    </message>
    <message>
        <source>The plant input map's offset must be a finite number of volts.</source>
        <translation>O deslocamento do mapa de entrada da planta deve ser um número finito de volts.</translation>
    </message>
    <message>
        <source>The plant input map's limits must be above 0 V.</source>
        <translation>Os limites do mapa de entrada da planta devem ser maiores que 0 V.</translation>
    </message>
</context>
<context>
    <name>rehab::device</name>
    <message>
        <source>%1 = %2 is negative: the firmware reads exactly 11 characters and a negative value with 4 decimals needs 12. Nothing was sent; change the design so that %1 is not negative.</source>
        <translation>%1 = %2 é negativo: o firmware lê exatamente 11 caracteres e um valor negativo com 4 casas decimais precisa de 12. Nada foi enviado; altere o projeto para que %1 não seja negativo.</translation>
    </message>
    <message>
        <source>%1 = %2 cannot be written in the firmware's 11-character format. Nothing was sent.</source>
        <translation>%1 = %2 não pode ser escrito no formato de 11 caracteres do firmware. Nada foi enviado.</translation>
    </message>
    <message>
        <source>TS must be above 0 s. Nothing was sent.</source>
        <translation>TS deve ser maior que 0 s. Nada foi enviado.</translation>
    </message>
    <message>
        <source>N = %1 increments does not fit Timer 0 (1 .. 65535). Nothing was sent; choose another sampling time or clock.</source>
        <translation>N = %1 incrementos não cabe no Timer 0 (1 .. 65535). Nada foi enviado; escolha outro tempo de amostragem ou outro clock.</translation>
    </message>
    <message>
        <source>%1 must be exactly %2 characters (got "%3", %4). Nothing was sent.</source>
        <translation>%1 deve ter exatamente %2 caracteres (recebido "%3", %4). Nada foi enviado.</translation>
    </message>
    <message>
        <source>%1 = "%2" contains a character the firmware cannot read. Nothing was sent.</source>
        <translation>%1 = "%2" contém um caractere que o firmware não consegue ler. Nada foi enviado.</translation>
    </message>
    <message>
        <source>%1 = "%2" is not a number the firmware can read. Nothing was sent.</source>
        <translation>%1 = "%2" não é um número que o firmware consiga ler. Nada foi enviado.</translation>
    </message>
    <message>
        <source>T0CON code "%1" is not one of 00 .. 08. Nothing was sent.</source>
        <translation>O código T0CON "%1" não está entre 00 .. 08. Nada foi enviado.</translation>
    </message>
    <message>
        <source>N must be at least 1 increment. Nothing was sent.</source>
        <translation>N deve ser de pelo menos 1 incremento. Nada foi enviado.</translation>
    </message>
    <message>
        <source>The board started its boot readout instead of the configuration prompt: SW1 is in normal mode. Set SW1 (RE0) to config (0) and reset the board.</source>
        <translation>A placa começou a leitura de inicialização em vez do pedido de configuração: a SW1 está no modo normal. Coloque a SW1 (RE0) em configuração (0) e reinicie a placa.</translation>
    </message>
    <message>
        <source>The readout ended after %1 of 7 parameters; the board's firmware may differ from the thesis's appendix F.</source>
        <translation>A leitura terminou após %1 de 7 parâmetros; o firmware da placa pode ser diferente do apêndice F da dissertação.</translation>
    </message>
    <message>
        <source>Header %1 of the readout is damaged: "%2".</source>
        <translation>O cabeçalho %1 da leitura está danificado: "%2".</translation>
    </message>
    <message>
        <source>Parameter %1 of the readout is "%2" where the firmware prints %3 there; the readout is damaged or began in the middle. Reset the board and read again.</source>
        <translation>O parâmetro %1 da leitura é "%2", onde o firmware imprime %3; a leitura está danificada ou começou no meio. Reinicie a placa e leia de novo.</translation>
    </message>
    <message>
        <source>The value line of %1 has no "=": "%2".</source>
        <translation>A linha de valor de %1 não tem "=": "%2".</translation>
    </message>
    <message>
        <source>The readout has more than 7 parameters; the board's firmware may differ from the thesis's appendix F.</source>
        <translation>A leitura tem mais de 7 parâmetros; o firmware da placa pode ser diferente do apêndice F da dissertação.</translation>
    </message>
    <message>
        <source>%1 (sent %2, the board holds %3)</source>
        <translation>%1 (enviado %2, a placa contém %3)</translation>
    </message>
    <message>
        <source>%1 (sent %2, not stored: the firmware uses its default %3)</source>
        <translation>%1 (enviado %2, não gravado: o firmware usa seu padrão %3)</translation>
    </message>
    <message>
        <source>Verified: the board's readout shows exactly the configuration sent (%1).</source>
        <translation>Verificado: a leitura da placa mostra exatamente a configuração enviada (%1).</translation>
    </message>
    <message>
        <source>NOT verified: the board does not hold what was sent: %1. The board now holds a partial or different configuration, which the firmware completes with its built-in defaults. Do not use it on a patient: set SW1 to config, reset the board and push again.</source>
        <translation>NÃO verificado: a placa não contém o que foi enviado: %1. A placa agora tem uma configuração parcial ou diferente, que o firmware completa com seus valores padrão. Não a use em um paciente: coloque a SW1 em configuração, reinicie a placa e envie novamente.</translation>
    </message>
    <message>
        <source>fault "%1" is not drop:N, corrupt:N, stop:N or disconnect:N with N the configuration character (0 .. 61)</source>
        <translation>a falha "%1" não é drop:N, corrupt:N, stop:N ou disconnect:N, com N o caractere da configuração (0 .. 61)</translation>
    </message>
    <message>
        <source>"%1" is not a fault; use drop:N, corrupt:N, stop:N or disconnect:N (N counts received frames from 0)</source>
        <translation>"%1" não é uma falha; use drop:N, corrupt:N, stop:N ou disconnect:N (N conta os quadros recebidos a partir de 0)</translation>
    </message>
    <message>
        <source>Line %1 of the flow script: write "time_s flow" or "time_s command" (e.g. "1.5 0.4" or "2 forward").</source>
        <translation>Linha %1 do roteiro de fluxo: escreva "tempo_s fluxo" ou "tempo_s comando" (por exemplo "1.5 0.4" ou "2 forward").</translation>
    </message>
    <message>
        <source>Line %1 of the flow script: the times must not decrease.</source>
        <translation>Linha %1 do roteiro de fluxo: os tempos não podem diminuir.</translation>
    </message>
    <message>
        <source>Line %1 of the flow script: "%2" is neither a number nor a command (stop, forward, backward, left, right).</source>
        <translation>Linha %1 do roteiro de fluxo: "%2" não é um número nem um comando (stop, forward, backward, left, right).</translation>
    </message>
    <message>
        <source>Cannot read the flow script %1: %2.</source>
        <translation>Não foi possível ler o roteiro de fluxo %1: %2.</translation>
    </message>
    <message>
        <source>%1 = %L2 is outside %3: accepted %L4 .. %L5%6. Nothing was sent.</source>
        <translation>%1 = %L2 está fora d%3: aceito %L4 .. %L5%6. Nada foi enviado.</translation>
    </message>
    <message>
        <source>%1 = %L2 cannot be held by the PIC's 32-bit float: accepted 0 or %L3 .. %L4 in magnitude. Nothing was sent.</source>
        <translation>%1 = %L2 não cabe no float de 32 bits do PIC: aceito 0 ou %L3 .. %L4 em módulo. Nada foi enviado.</translation>
    </message>
    <message>
        <source>%1 = %L2: the firmware computes %3 = %L4 in its 32-bit float instead of %L5 (more than %L6 % off), another controller: accepted %1 = 0 or %L7 .. %L8. Nothing was sent.</source>
        <translation>%1 = %L2: o firmware calcula %3 = %L4 no seu float de 32 bits em vez de %L5 (mais de %L6 % de diferença), outro controlador: aceito %1 = 0 ou %L7 .. %L8. Nada foi enviado.</translation>
    </message>
    <message>
        <source>The clock %L1 MHz is outside what the PIC18F4520 runs at: accepted above 0 and up to %L2 MHz. Nothing was sent.</source>
        <translation>O clock de %L1 MHz está fora do que o PIC18F4520 suporta: aceito acima de 0 e até %L2 MHz. Nada foi enviado.</translation>
    </message>
    <message>
        <source>what Timer 0 gives at %L1 MHz with time for the control law</source>
        <translation>o que o Timer 0 fornece a %L1 MHz com tempo para a lei de controle</translation>
    </message>
    <message>
        <source>the range of the design</source>
        <translation>a faixa do projeto</translation>
    </message>
    <message>
        <source>the firmware's A/D range</source>
        <translation>a faixa do A/D do firmware</translation>
    </message>
    <message>
        <source> For TS = %L1 s use N = %2 and T0CON %3.</source>
        <translation> Para TS = %L1 s use N = %2 e T0CON %3.</translation>
    </message>
    <message>
        <source>N = %1 with T0CON %2 gives a sampling period of %L3 s at %L4 MHz, but TS = %L5 s: accepted within one timer count (%L6 s) of TS.%7 Nothing was sent.</source>
        <translation>N = %1 com T0CON %2 dá um período de amostragem de %L3 s a %L4 MHz, mas TS = %L5 s: aceito a até uma contagem do timer (%L6 s) de TS.%7 Nada foi enviado.</translation>
    </message>
    <message>
        <source>Cannot open %1: no such port. Check the cable and the port name (rehabctl device ports, or ls /dev/ttyUSB*).</source>
        <translation>Não foi possível abrir %1: a porta não existe. Verifique o cabo e o nome da porta (rehabctl device ports, ou ls /dev/ttyUSB*).</translation>
    </message>
    <message>
        <source>Cannot open %1.</source>
        <translation>Não foi possível abrir %1.</translation>
    </message>
    <message>
        <source>as sent</source>
        <translation>como enviado</translation>
    </message>
    <message>
        <source>DIFFERENT</source>
        <translation>DIFERENTE</translation>
    </message>
    <message>
        <source>NOT STORED: the firmware runs its default</source>
        <translation>NÃO GRAVADO: o firmware usa seu padrão</translation>
    </message>
    <message>
        <source>sent %1</source>
        <translation>enviado %1</translation>
    </message>
    <message>
        <source>holds %1</source>
        <translation>contém %1</translation>
    </message>
    <message>
        <source>No boot readout within %1 s: what the board holds is not known. %2</source>
        <translation>Nenhuma leitura de inicialização em %1 s: não se sabe o que a placa contém. %2</translation>
    </message>
    <message>
        <source>What the board holds is not known; if SW1 was at config, set it to normal and read it with rehabctl device read.</source>
        <translation>Não se sabe o que a placa contém; se SW1 estava em configuração, coloque-a em normal e leia com rehabctl device read.</translation>
    </message>
    <message>
        <source>blank</source>
        <translation>apagado</translation>
    </message>
    <message>
        <source>its CRC-32 does not match (a torn or damaged record)</source>
        <translation>seu CRC-32 não confere (registro incompleto ou danificado)</translation>
    </message>
    <message>
        <source>entry %1 is not parameter %2</source>
        <translation>a entrada %1 não é o parâmetro %2</translation>
    </message>
    <message>
        <source>no flash file yet</source>
        <translation>ainda não há arquivo de flash</translation>
    </message>
    <message>
        <source>sector %1: %2</source>
        <translation>setor %1: %2</translation>
    </message>
    <message>
        <source>no valid record (%1)</source>
        <translation>nenhum registro válido (%1)</translation>
    </message>
    <message>
        <source>Cannot open the flash file %1: %2.</source>
        <translation>Não foi possível abrir o arquivo de flash %1: %2.</translation>
    </message>
    <message>
        <source>Cannot write the flash file %1: %2.</source>
        <translation>Não foi possível gravar o arquivo de flash %1: %2.</translation>
    </message>
    <message>
        <source>power cut while programming the flash</source>
        <translation>falta de energia durante a gravação da flash</translation>
    </message>
    <message>
        <source>the flash does not read back what was programmed</source>
        <translation>a leitura da flash não confere com o que foi gravado</translation>
    </message>
    <message>
        <source>not a format-%1 record of %2 parameters (nor a format-%3 record of %4)</source>
        <translation>não é um registro de formato %1 com %2 parâmetros (nem um registro de formato %3 com %4)</translation>
    </message>
</context>
<context>
    <name>rehab::device::AuditLog</name>
    <message>
        <source>Cannot create the folder of the audit log %1.</source>
        <translation>Não foi possível criar a pasta do registro de auditoria %1.</translation>
    </message>
    <message>
        <source>Cannot write the audit log %1: %2.</source>
        <translation>Não foi possível gravar o registro de auditoria %1: %2.</translation>
    </message>
</context>
<context>
    <name>rehab::device::DevsimRegistry</name>
    <message>
        <source>Cannot create %1.</source>
        <translation>Não é possível criar %1.</translation>
    </message>
    <message>
        <source>Cannot write %1: %2.</source>
        <translation>Não é possível gravar %1: %2.</translation>
    </message>
</context>
<context>
    <name>rehab::device::DspEngine</name>
    <message>
        <source>there is no parameter %1</source>
        <translation>não existe o parâmetro %1</translation>
    </message>
    <message>
        <source>The configuration has %1 values; the chair has %2 parameters.</source>
        <translation>A configuração tem %1 valores; a cadeira tem %2 parâmetros.</translation>
    </message>
    <message>
        <source>no answer</source>
        <translation>sem resposta</translation>
    </message>
    <message>
        <source>%1 after %2 tries; check the cable and that the chair is powered, then try again.</source>
        <translation>%1 após %2 tentativas; verifique o cabo e se a cadeira está ligada, e tente de novo.</translation>
    </message>
    <message>
        <source>no answer within %1 ms</source>
        <translation>sem resposta em %1 ms</translation>
    </message>
    <message>
        <source>the chair reported a damaged frame (%1)</source>
        <translation>a cadeira relatou um quadro danificado (%1)</translation>
    </message>
    <message>
        <source>the chair refused the request: %1</source>
        <translation>a cadeira recusou o pedido: %1</translation>
    </message>
    <message>
        <source>The chair's IDENTITY answer is malformed (%1 bytes); is this a wheelchair DSP?</source>
        <translation>A resposta IDENTITY da cadeira está malformada (%1 bytes); isto é um DSP de cadeira de rodas?</translation>
    </message>
    <message>
        <source>The chair speaks protocol %1.%2; this workbench speaks %3.%4. Update the firmware or the workbench.</source>
        <translation>A cadeira fala o protocolo %1.%2; esta bancada fala %3.%4. Atualize o firmware ou a bancada.</translation>
    </message>
    <message>
        <source>The chair has %1 parameters; this workbench knows %2. Update the firmware or the workbench.</source>
        <translation>A cadeira tem %1 parâmetros; esta bancada conhece %2. Atualize o firmware ou a bancada.</translation>
    </message>
    <message>
        <source>the chair's answer for parameter %1 is malformed</source>
        <translation>a resposta da cadeira para o parâmetro %1 está malformada</translation>
    </message>
    <message>
        <source>the COMMITTED answer is malformed</source>
        <translation>a resposta COMMITTED está malformada</translation>
    </message>
    <message>
        <source>the HASH answer is malformed</source>
        <translation>a resposta HASH está malformada</translation>
    </message>
    <message>
        <source>%1: sent %2, the chair holds %3 (%4)</source>
        <translation>%1: enviado %2, a cadeira guarda %3 (%4)</translation>
    </message>
    <message>
        <source>The chair did not take every value, so nothing was committed: %1. Fix the configuration and push again.</source>
        <translation>A cadeira não aceitou todos os valores, então nada foi gravado: %1. Corrija a configuração e envie de novo.</translation>
    </message>
    <message>
        <source>Committed, but the chair's set does not match what was sent: expected hash %1, flash %2, RAM %3. Push again.</source>
        <translation>Gravado, mas o conjunto da cadeira não confere com o enviado: hash esperado %1, flash %2, RAM %3. Envie de novo.</translation>
    </message>
    <message>
        <source>No identity from the chair on %1: %2</source>
        <translation>Nenhuma identificação da cadeira em %1: %2</translation>
    </message>
    <message>
        <source>Reading %1: %2</source>
        <translation>Lendo %1: %2</translation>
    </message>
    <message>
        <source>Writing %1 failed: %2 Nothing was committed: the chair's flash still holds its previous set.</source>
        <translation>A escrita de %1 falhou: %2 Nada foi gravado: a flash da cadeira ainda guarda o conjunto anterior.</translation>
    </message>
    <message>
        <source>Commit failed: %1 The values are in the chair's RAM only and are lost at power-off.</source>
        <translation>A gravação falhou: %1 Os valores estão só na RAM da cadeira e se perdem ao desligar.</translation>
    </message>
    <message>
        <source>Committed, but the re-read failed: %1 Read the chair again to verify.</source>
        <translation>Gravado, mas a releitura falhou: %1 Leia a cadeira de novo para verificar.</translation>
    </message>
    <message>
        <source>the link failed: %1</source>
        <translation>o enlace falhou: %1</translation>
    </message>
    <message>
        <source>the port closed</source>
        <translation>a porta foi fechada</translation>
    </message>
    <message>
        <source>Cancelled. %1</source>
        <translation>Cancelado. %1</translation>
    </message>
    <message>
        <source>Nothing was changed on the chair.</source>
        <translation>Nada foi alterado na cadeira.</translation>
    </message>
    <message>
        <source>The chair holds the pushed set in RAM and in flash (hash %1): verified.</source>
        <translation>A cadeira guarda o conjunto enviado na RAM e na flash (hash %1): verificado.</translation>
    </message>
    <message>
        <source>Committed to flash (hash %1), but not verified: read the chair to check what it holds.</source>
        <translation>Gravado na flash (hash %1), mas não verificado: leia a cadeira para conferir o que ela guarda.</translation>
    </message>
    <message>
        <source>All %1 values are in the chair's RAM; the commit was sent but not confirmed, so its flash holds either the previous set or the new one: read the chair before driving it.</source>
        <translation>Os %1 valores estão na RAM da cadeira; a gravação foi pedida mas não confirmada, então a flash guarda o conjunto anterior ou o novo: leia a cadeira antes de conduzi-la.</translation>
    </message>
    <message>
        <source>%1 of %2 values confirmed in the chair's RAM (the next one may have been taken too); nothing was committed: its flash still holds its previous set, which it loads again at power-off.</source>
        <translation>%1 de %2 valores confirmados na RAM da cadeira (o seguinte pode ter sido aceito também); nada foi gravado: a flash ainda guarda o conjunto anterior, que a cadeira carrega de novo ao ligar.</translation>
    </message>
    <message>
        <source>One parameter may have changed in the chair's RAM; nothing was committed.</source>
        <translation>Um parâmetro pode ter mudado na RAM da cadeira; nada foi gravado.</translation>
    </message>
    <message>
        <source>A commit was sent: its flash holds either the previous set or the one in RAM; read the chair.</source>
        <translation>Uma gravação foi pedida: a flash guarda o conjunto anterior ou o da RAM; leia a cadeira.</translation>
    </message>
    <message>
        <source>The chair's firmware speaks an older or newer protocol than this workbench's %1.%2 (it refused HELLO %1.%2). Protocol 2.0 carries the driving profile (deceleration, tremor damping, hard threshold, turning while moving); a 1.x chair cannot hold it. Update the chair's firmware to protocol %1.x, or use a workbench that speaks the chair's version.</source>
        <translation>O firmware da cadeira fala um protocolo mais antigo ou mais novo que o %1.%2 desta bancada (recusou o HELLO %1.%2). O protocolo 2.0 leva o perfil de condução (desaceleração, amortecimento de tremor, limiar forte, girar em movimento); uma cadeira 1.x não consegue guardá-lo. Atualize o firmware da cadeira para o protocolo %1.x, ou use uma bancada que fale a versão da cadeira.</translation>
    </message>
    <message>
        <source>The chair did not turn its hard sip-and-puff level off before the push (it holds %1, %2), so nothing was written: check the link and push again.</source>
        <translation>A cadeira não desligou o seu nível forte de sopro e sucção antes do envio (ela guarda %1, %2), então nada foi escrito: verifique a conexão e envie de novo.</translation>
    </message>
</context>
<context>
    <name>rehab::device::DspLinkWorker</name>
    <message>
        <source>the port was closed</source>
        <translation>a porta foi fechada</translation>
    </message>
    <message>
        <source>the link is busy with another request</source>
        <translation>a conexão está ocupada com outro pedido</translation>
    </message>
    <message>
        <source>the port is not open</source>
        <translation>a porta não está aberta</translation>
    </message>
</context>
<context>
    <name>rehab::device::Pic18PushEngine</name>
    <message>
        <source>The board sent more than %1 bytes without the expected answer; it is not running the configuration dialogue of the thesis's firmware.</source>
        <translation>A placa enviou mais de %1 bytes sem a resposta esperada; ela não está executando o diálogo de configuração do firmware da dissertação.</translation>
    </message>
    <message>
        <source>The board cancelled the configuration (it did not receive a `C`). Reset the board with SW1 at config and push again.</source>
        <translation>A placa cancelou a configuração (não recebeu um `C`). Reinicie a placa com a SW1 em configuração e envie novamente.</translation>
    </message>
    <message>
        <source>All 62 characters were echoed, but the board's readout cannot be read: %1</source>
        <translation>Os 62 caracteres foram ecoados, mas a leitura da placa não pode ser interpretada: %1</translation>
    </message>
    <message>
        <source>The board holds the configuration sent and runs it.</source>
        <translation>A placa contém a configuração enviada e a executa.</translation>
    </message>
    <message>
        <source>The board holds a partial or different configuration, completed with the firmware's defaults.</source>
        <translation>A placa contém uma configuração parcial ou diferente, completada com os valores padrão do firmware.</translation>
    </message>
    <message>
        <source>No configuration prompt from the board within %1 s. Check the cable and the port, set SW1 to config and reset the board.</source>
        <translation>Nenhum pedido de configuração da placa em %1 s. Verifique o cabo e a porta, coloque a SW1 em configuração e reinicie a placa.</translation>
    </message>
    <message>
        <source>The board echoed the `C` as a character: it was in the middle of an earlier configuration and stored it as part of a value.</source>
        <translation>A placa ecoou o `C` como um caractere: ela estava no meio de uma configuração anterior e o gravou como parte de um valor.</translation>
    </message>
    <message>
        <source>No configuration prompt from the board within %1 s, and no answer to `C`. Check the cable and the port, set SW1 to config and reset the board.</source>
        <translation>Nenhum pedido de configuração da placa em %1 s, e nenhuma resposta ao `C`. Verifique o cabo e a porta, coloque a SW1 em configuração e reinicie a placa.</translation>
    </message>
    <message>
        <source>The board did not answer the `C` within %1 s.</source>
        <translation>A placa não respondeu ao `C` em %1 s.</translation>
    </message>
    <message>
        <source>The board did not ask for %1 within %2 s: it stopped answering.</source>
        <translation>A placa não pediu %1 em %2 s: ela parou de responder.</translation>
    </message>
    <message>
        <source>No echo for %1 character %2 of %3 within %4 ms: the character or its echo was lost, or the board stopped answering.</source>
        <translation>Sem eco para %1, caractere %2 de %3, em %4 ms: o caractere ou seu eco se perdeu, ou a placa parou de responder.</translation>
    </message>
    <message>
        <source>All 62 characters were echoed, but the board's readout stopped or did not come (silent for %1 s).</source>
        <translation>Os 62 caracteres foram ecoados, mas a leitura da placa parou ou não veio (silêncio por %1 s).</translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation>Cancelado.</translation>
    </message>
    <message>
        <source>The connection to the board was lost: %1.</source>
        <translation>A conexão com a placa foi perdida: %1.</translation>
    </message>
    <message>
        <source>Set SW1 to config, reset the board and push again before using it.</source>
        <translation>Coloque a SW1 em configuração, reinicie a placa e envie novamente antes de usá-la.</translation>
    </message>
    <message>
        <source>Nothing was sent: the board keeps the configuration it had.</source>
        <translation>Nada foi enviado: a placa mantém a configuração que tinha.</translation>
    </message>
    <message>
        <source>Only the `C` was sent. If the board received it, it has written the TS marker, waits for TS and otherwise keeps the configuration it had; if its EEPROM held no TS before, it now reads garbage for TS. %1</source>
        <translation>Somente o `C` foi enviado. Se a placa o recebeu, ela gravou o marcador de TS, espera o TS e, fora isso, mantém a configuração que tinha; se a EEPROM não tinha TS antes, agora ela lê lixo para TS. %1</translation>
    </message>
    <message>
        <source>All 62 characters were stored and echoed, but the readout was not checked: reset the board with SW1 at normal and read its configuration (rehabctl device read) to verify it.</source>
        <translation>Os 62 caracteres foram gravados e ecoados, mas a leitura não foi conferida: reinicie a placa com a SW1 em normal e leia a configuração (rehabctl device read) para verificá-la.</translation>
    </message>
    <message>
        <source>%1 is partly written (%2 of %3 characters confirmed%4; the rest of it is what the EEPROM held before)</source>
        <translation>%1 está escrito em parte (%2 de %3 caracteres confirmados%4; o restante é o que a EEPROM tinha antes)</translation>
    </message>
    <message>
        <source>, one more sent without its echo: it may or may not be stored</source>
        <translation>, mais um enviado sem eco: ele pode ou não ter sido gravado</translation>
    </message>
    <message>
        <source>The board holds a PARTIAL configuration: %1 of 62 characters confirmed.</source>
        <translation>A placa contém uma configuração PARCIAL: %1 de 62 caracteres confirmados.</translation>
    </message>
    <message>
        <source>Stored as sent: %1.</source>
        <translation>Gravado como enviado: %1.</translation>
    </message>
    <message>
        <source>Not written: %1 (the board keeps what its EEPROM held there, or runs the firmware's defaults where nothing was stored).</source>
        <translation>Não escrito: %1 (a placa mantém o que a EEPROM tinha ali, ou usa os valores padrão do firmware onde nada foi gravado).</translation>
    </message>
    <message>
        <source>The board waits for the remaining characters; after a reset it runs this partial configuration completed with old values or defaults.</source>
        <translation>A placa espera os caracteres restantes; após reiniciar, ela executa esta configuração parcial completada com valores antigos ou padrão.</translation>
    </message>
    <message>
        <source>Echo mismatch at %1 character %2 of %3: sent '%4', the board echoed '%5', which is what it stored in EEPROM; the push stopped there.</source>
        <translation>Eco diferente em %1, caractere %2 de %3: enviado '%4', a placa ecoou '%5', que é o que ela gravou na EEPROM; o envio parou aí.</translation>
    </message>
    <message>
        <source>%1 is partly written (%2 of %3 characters confirmed, then character %4 stored as '%5' instead of '%6'; the rest of it is what the EEPROM held before)</source>
        <translation>%1 está escrito em parte (%2 de %3 caracteres confirmados, depois o caractere %4 gravado como '%5' em vez de '%6'; o restante é o que a EEPROM tinha antes)</translation>
    </message>
</context>
<context>
    <name>rehab::device::Pic18ReadEngine</name>
    <message>
        <source>The board sent more than %1 bytes without a boot readout.</source>
        <translation>A placa enviou mais de %1 bytes sem uma leitura de inicialização.</translation>
    </message>
    <message>
        <source>The board's boot readout stopped before its end.</source>
        <translation>A leitura de inicialização da placa parou antes do fim.</translation>
    </message>
    <message>
        <source>No boot readout from the board within %1 s. Reset the board (SW1 at normal) after starting the read.</source>
        <translation>Nenhuma leitura de inicialização da placa em %1 s. Reinicie a placa (SW1 em normal) depois de iniciar a leitura.</translation>
    </message>
    <message>
        <source>The connection to the board was lost: %1.</source>
        <translation>A conexão com a placa foi perdida: %1.</translation>
    </message>
</context>
<context>
    <name>rehab::device::Pic18Session</name>
    <message>
        <source>cancelled</source>
        <translation>cancelado</translation>
    </message>
</context>
<context>
    <name>rehab::device::Pic18VirtualDevice</name>
    <message>
        <source>Give the path where the virtual board's link is created.</source>
        <translation>Informe o caminho onde o link da placa virtual será criado.</translation>
    </message>
    <message>
        <source>The time scale must be above 0 and at most 100 (1 is real time).</source>
        <translation>A escala de tempo deve ser maior que 0 e no máximo 100 (1 é tempo real).</translation>
    </message>
    <message>
        <source>Cannot use %1 as the EEPROM file: %2.</source>
        <translation>Não foi possível usar %1 como arquivo da EEPROM: %2.</translation>
    </message>
    <message>
        <source>Cannot open the EEPROM file %1.</source>
        <translation>Não foi possível abrir o arquivo da EEPROM %1.</translation>
    </message>
    <message>
        <source>Cannot create a pseudo-terminal: %1.</source>
        <translation>Não foi possível criar um pseudoterminal: %1.</translation>
    </message>
    <message>
        <source>%1 exists and is not a link; choose another path for the virtual board.</source>
        <translation>%1 existe e não é um link; escolha outro caminho para a placa virtual.</translation>
    </message>
    <message>
        <source>Cannot create the link %1: %2.</source>
        <translation>Não foi possível criar o link %1: %2.</translation>
    </message>
</context>
<context>
    <name>rehab::device::SerialLink</name>
    <message>
        <source>Cannot open %1: %2. Check the port name and that no other program uses it.</source>
        <translation>Não foi possível abrir %1: %2. Verifique o nome da porta e se nenhum outro programa a está usando.</translation>
    </message>
    <message>
        <source>Cannot configure %1 for %2 baud 8N1: %3.</source>
        <translation>Não foi possível configurar %1 para %2 baud 8N1: %3.</translation>
    </message>
    <message>
        <source>The port is not open.</source>
        <translation>A porta não está aberta.</translation>
    </message>
    <message>
        <source>Writing to %1 failed: %2.</source>
        <translation>Falha ao escrever em %1: %2.</translation>
    </message>
    <message>
        <source>%1 disappeared (unplugged, or the board's link was closed)</source>
        <translation>%1 desapareceu (desconectado, ou o link da placa foi fechado)</translation>
    </message>
    <message>
        <source>%1 stopped working (%2); if the adapter was unplugged, plug it in again</source>
        <translation>%1 parou de funcionar (%2); se o adaptador foi desconectado, conecte-o novamente</translation>
    </message>
</context>
<context>
    <name>rehab::device::WheelchairVirtualDevice</name>
    <message>
        <source>Give the path where the virtual chair's link is created.</source>
        <translation>Informe o caminho onde o enlace da cadeira virtual é criado.</translation>
    </message>
    <message>
        <source>Cannot create a pseudo-terminal: %1.</source>
        <translation>Não foi possível criar um pseudoterminal: %1.</translation>
    </message>
    <message>
        <source>%1 exists and is not a link; choose another path for the virtual chair.</source>
        <translation>%1 existe e não é um enlace; escolha outro caminho para a cadeira virtual.</translation>
    </message>
    <message>
        <source>Cannot create the link %1: %2.</source>
        <translation>Não foi possível criar o link %1: %2.</translation>
    </message>
</context>
<context>
    <name>rehab::device::dsp</name>
    <message>
        <source>the frame's CRC did not match (the line corrupted it)</source>
        <translation>o CRC do quadro não conferiu (a linha o corrompeu)</translation>
    </message>
    <message>
        <source>the frame's length byte is above the largest payload</source>
        <translation>o byte de comprimento do quadro excede a maior carga útil</translation>
    </message>
    <message>
        <source>the device does not know the message type</source>
        <translation>o dispositivo não conhece o tipo de mensagem</translation>
    </message>
    <message>
        <source>the payload's size does not fit the message type</source>
        <translation>o tamanho da carga útil não corresponde ao tipo de mensagem</translation>
    </message>
    <message>
        <source>the device has no parameter with that id</source>
        <translation>o dispositivo não tem parâmetro com esse id</translation>
    </message>
    <message>
        <source>writing the flash failed; the previous set is still in flash</source>
        <translation>a gravação da flash falhou; o conjunto anterior continua na flash</translation>
    </message>
    <message>
        <source>the device speaks another major protocol version</source>
        <translation>o dispositivo fala outra versão principal do protocolo</translation>
    </message>
    <message>
        <source>unknown error code %1</source>
        <translation>código de erro desconhecido %1</translation>
    </message>
    <message>
        <source>stored as sent</source>
        <translation>guardado como enviado</translation>
    </message>
    <message>
        <source>outside the range: the device holds the nearest limit</source>
        <translation>fora da faixa: o dispositivo guarda o limite mais próximo</translation>
    </message>
    <message>
        <source>refused: not a finite number</source>
        <translation>recusado: não é um número finito</translation>
    </message>
    <message>
        <source>refused: inconsistent with the other sip-and-puff parameters</source>
        <translation>recusado: inconsistente com os outros parâmetros de sopro e sucção</translation>
    </message>
    <message>
        <source>rounded to an integer</source>
        <translation>arredondado para um inteiro</translation>
    </message>
    <message>
        <source>unknown status %1</source>
        <translation>estado desconhecido %1</translation>
    </message>
</context>
<context>
    <name>rehab::eenm</name>
    <message>
        <source>DANGER: the controller asked for %1 V, outside the D/A range, and the firmware's code wrapped around (first at t = %2 s, %3 samples in all): the stimulator output jumps to the opposite end. Widen the D/A range, lower the gains, use the derivative on the measurement, or ask for a longer settling time.</source>
        <translation>PERIGO: o controlador pediu %1 V, fora da faixa do D/A, e o código do firmware deu a volta (primeiro em t = %2 s, %3 amostras ao todo): a saída do estimulador salta para o extremo oposto. Amplie a faixa do D/A, reduza os ganhos, use a derivada sobre a medição ou peça um tempo de estabelecimento maior.</translation>
    </message>
    <message>
        <source>The controller output went beyond the D/A range for %1 samples and was held at its limit; the response is slower than designed.</source>
        <translation>A saída do controlador passou da faixa do D/A durante %1 amostras e foi mantida no limite; a resposta fica mais lenta que o projetado.</translation>
    </message>
    <message>
        <source>The stimulator output was at its limit for %1 samples.</source>
        <translation>A saída do estimulador ficou no limite durante %1 amostras.</translation>
    </message>
    <message>
        <source>The force signal left the A/D range for %1 samples; widen the A/D range.</source>
        <translation>O sinal de força saiu da faixa do A/D durante %1 amostras; amplie a faixa do A/D.</translation>
    </message>
    <message>
        <source>The simulated loop is unstable: its output grew without bound. Do not use these gains.</source>
        <translation>A malha simulada é instável: sua saída cresceu sem limite. Não use estes ganhos.</translation>
    </message>
    <message>
        <source>%1 = %2 needs %3 bits of mantissa, more than IEEE single precision has: the firmware will lose it to rounding.</source>
        <translation>%1 = %2 precisa de %3 bits de mantissa, mais do que a precisão simples IEEE tem: o firmware o perderá no arredondamento.</translation>
    </message>
    <message>
        <source>The A/D has %1 bits; %2 are needed for a precision of %3 % of the setpoint.</source>
        <translation>O A/D tem %1 bits; são necessários %2 para uma precisão de %3 % da referência.</translation>
    </message>
    <message>
        <source>The D/A has %1 bits; %2 are needed for a precision of %3 % of the setpoint.</source>
        <translation>O D/A tem %1 bits; são necessários %2 para uma precisão de %3 % da referência.</translation>
    </message>
    <message>
        <source>The loop could not be simulated for this plant.</source>
        <translation>Não foi possível simular a malha para esta planta.</translation>
    </message>
    <message>
        <source>The response has not settled within the %1 s simulated; simulate longer or check the design.</source>
        <translation>A resposta não se estabeleceu nos %1 s simulados; simule por mais tempo ou verifique o projeto.</translation>
    </message>
    <message>
        <source>Average patient (EENM-PID program)</source>
        <translation>Paciente médio (programa EENM-PID)</translation>
    </message>
    <message>
        <source>Patient 1 (Law &amp; Shields 2006)</source>
        <translation>Paciente 1 (Law &amp; Shields 2006)</translation>
    </message>
    <message>
        <source>Patient 2 (Law &amp; Shields 2006)</source>
        <translation>Paciente 2 (Law &amp; Shields 2006)</translation>
    </message>
    <message>
        <source>Patient 3 (Law &amp; Shields 2006)</source>
        <translation>Paciente 3 (Law &amp; Shields 2006)</translation>
    </message>
    <message>
        <source>Patient 4 (Law &amp; Shields 2006)</source>
        <translation>Paciente 4 (Law &amp; Shields 2006)</translation>
    </message>
    <message>
        <source>%1 must be a number above 0 and at most %2%3 (got %4).</source>
        <translation>%1 deve ser um número acima de 0 e no máximo %2%3 (recebido %4).</translation>
    </message>
    <message>
        <source>The clock must be above 0 and at most 1000 MHz (got %1).</source>
        <translation>A frequência deve estar acima de 0 e no máximo 1000 MHz (recebido %1).</translation>
    </message>
    <message>
        <source>Ts must be a positive number of seconds (got %1).</source>
        <translation>Ts deve ser um número positivo de segundos (recebido %1).</translation>
    </message>
    <message>
        <source>Ts = %1 s is too long for Timer 0 at %2 MHz: even the 1:256 prescaler reaches only %3 s. Use a shorter Ts or a slower clock.</source>
        <translation>Ts = %1 s é longo demais para o Timer 0 a %2 MHz: mesmo o prescaler 1:256 alcança apenas %3 s. Use um Ts menor ou uma frequência mais baixa.</translation>
    </message>
    <message>
        <source>Ts = %1 s is shorter than one Timer 0 increment at %2 MHz (%3 s).</source>
        <translation>Ts = %1 s é menor que um incremento do Timer 0 a %2 MHz (%3 s).</translation>
    </message>
    <message>
        <source>Timer 0 cannot make exactly Ts = %1 s at %2 MHz: it will sample every %3 s (%4 % off). The controller still computes with Ts = %1 s; choose a Ts that is a whole number of %5 s steps to remove the mismatch.</source>
        <translation>O Timer 0 não consegue gerar exatamente Ts = %1 s a %2 MHz: ele amostrará a cada %3 s (%4 % de diferença). O controlador continua calculando com Ts = %1 s; escolha um Ts que seja um número inteiro de passos de %5 s para eliminar a diferença.</translation>
    </message>
    <message>
        <source>The plant could not be discretized at Ts = %1 s.</source>
        <translation>Não foi possível discretizar a planta com Ts = %1 s.</translation>
    </message>
    <message>
        <source>The discretized plant has a zero at the target pole; change Ts or the settling time.</source>
        <translation>A planta discretizada tem um zero no polo desejado; mude Ts ou o tempo de estabelecimento.</translation>
    </message>
    <message>
        <source>Ts must be a sampling time above 0 and at most 10 s (got %1).</source>
        <translation>Ts deve ser um tempo de amostragem acima de 0 e no máximo 10 s (recebido %1).</translation>
    </message>
    <message>
        <source>The settling time must be above 0 and at most 10000 s (got %1).</source>
        <translation>O tempo de estabelecimento deve estar acima de 0 e no máximo 10000 s (recebido %1).</translation>
    </message>
    <message>
        <source>The settling time %1 s is shorter than %2 samples of Ts = %3 s; ask for at least %4 s or a shorter Ts.</source>
        <translation>O tempo de estabelecimento de %1 s é menor que %2 amostras de Ts = %3 s; peça pelo menos %4 s ou um Ts menor.</translation>
    </message>
    <message>
        <source>psi must be above 0 and at most 10 (got %1).</source>
        <translation>psi deve estar acima de 0 e no máximo 10 (recebido %1).</translation>
    </message>
    <message>
        <source>The overshoot must be at least 0 % and below 100 % (got %1).</source>
        <translation>O sobressinal deve ser de pelo menos 0 % e abaixo de 100 % (recebido %1).</translation>
    </message>
    <message>
        <source>alpha must be above 0 and at most 1000 (got %1).</source>
        <translation>alfa deve estar acima de 0 e no máximo 1000 (recebido %1).</translation>
    </message>
    <message>
        <source>The controller held the stimulus at the clinical output limit for %1 samples; the force rises more slowly than designed.</source>
        <translation>O controlador manteve o estímulo no limite clínico de saída por %1 amostras; a força sobe mais devagar que o projetado.</translation>
    </message>
    <message>
        <source>The recording's columns have different lengths.</source>
        <translation>As colunas do registro têm comprimentos diferentes.</translation>
    </message>
    <message>
        <source>The recording has %1 samples; at least %2 are needed to fit the muscle model.</source>
        <translation>O registro tem %1 amostras; são necessárias pelo menos %2 para ajustar o modelo do músculo.</translation>
    </message>
    <message>
        <source>The time column must increase in equal steps (row %1 breaks it); resample the recording.</source>
        <translation>A coluna de tempo deve crescer em passos iguais (a linha %1 quebra isso); reamostre o registro.</translation>
    </message>
    <message>
        <source>The stimulus never changes: there is no step to identify the muscle from.</source>
        <translation>O estímulo nunca muda: não há degrau a partir do qual identificar o músculo.</translation>
    </message>
    <message>
        <source>The stimulus does not end away from where it started: record one step, held to the end.</source>
        <translation>O estímulo não termina longe de onde começou: registre um degrau, mantido até o fim.</translation>
    </message>
    <message>
        <source>The step comes too late in the recording: keep recording at least %1 samples after it.</source>
        <translation>O degrau vem tarde demais no registro: continue registrando pelo menos %1 amostras depois dele.</translation>
    </message>
    <message>
        <source>The force is constant: the muscle did not respond, check the sensor and the electrodes.</source>
        <translation>A força é constante: o músculo não respondeu; verifique o sensor e os eletrodos.</translation>
    </message>
    <message>
        <source>The fit left the model's valid range (%1): the recording does not look like a muscle's step response.</source>
        <translation>O ajuste saiu da faixa válida do modelo (%1): o registro não parece a resposta ao degrau de um músculo.</translation>
    </message>
    <message>
        <source>A gain came out negative (Kp %1, Ki %2, Kd %3): this patient's muscle responds faster than the settling time asked for, and pole placement cannot slow it down with positive gains. Ask for a shorter settling time or use the z-plane method.</source>
        <translation>Um ganho saiu negativo (Kp %1, Ki %2, Kd %3): o músculo deste paciente responde mais rápido que o tempo de estabelecimento pedido, e a alocação de polos não consegue torná-lo mais lento com ganhos positivos. Peça um tempo de estabelecimento menor ou use o método do plano z.</translation>
    </message>
    <message>
        <source>The family must have between 1 and %1 plants (asked for %2).</source>
        <translation>A família deve ter entre 1 e %1 plantas (pedidas %2).</translation>
    </message>
    <message>
        <source>A plant of the family is invalid: %1</source>
        <translation>Uma planta da família é inválida: %1</translation>
    </message>
    <message>
        <source>DANGER: %1 of %2 patients in this range do not settle or are unstable with these gains (worst: %3). Do not use this design on a patient whose parameters are uncertain in this range; ask for a longer settling time.</source>
        <translation>PERIGO: %1 de %2 pacientes nesta faixa não se estabilizam ou ficam instáveis com estes ganhos (pior: %3). Não use este projeto em um paciente cujos parâmetros sejam incertos nesta faixa; peça um tempo de estabelecimento maior.</translation>
    </message>
    <message>
        <source>DANGER: for %1 of %2 patients the stimulator output wraps around (D/A out of range). Widen the D/A range or soften the design.</source>
        <translation>PERIGO: para %1 de %2 pacientes a saída do estimulador dá a volta (D/A fora da faixa). Amplie a faixa do D/A ou suavize o projeto.</translation>
    </message>
    <message>
        <source>Fatigue: the final fraction must be in (0, 1], and the fatigue time and duration positive.</source>
        <translation>Fadiga: a fração final deve estar em (0, 1], e o tempo de fadiga e a duração devem ser positivos.</translation>
    </message>
    <message>
        <source>%L1 % of the %2 patients meet the specification (settling within %L3 s, overshoot at most %L4 %, steady-state error at most %L5 % of the setpoint). Slowest settling: %L6 s (%7).</source>
        <translation>%L1 % dos %2 pacientes atendem à especificação (estabelecimento em até %L3 s, sobressinal de no máximo %L4 %, erro de regime de no máximo %L5 % da referência). Estabelecimento mais lento: %L6 s (%7).</translation>
    </message>
    <message>
        <source>The stimulus reaches its limit (or the D/A range) at t = %L1 s: from then on the controller cannot compensate further fatigue.</source>
        <translation>O estímulo atinge seu limite (ou a faixa do D/A) em t = %L1 s: a partir daí o controlador não consegue compensar mais fadiga.</translation>
    </message>
    <message>
        <source>The integral action keeps up: as the muscle's gain falls to %L1 % the force stays within %L2 V of the setpoint (worst %L3 V at t = %L4 s).</source>
        <translation>A ação integral acompanha: enquanto o ganho do músculo cai para %L1 %, a força fica a até %L2 V da referência (pior %L3 V em t = %L4 s).</translation>
    </message>
    <message>
        <source>The force drops behind the setpoint as the muscle tires: worst error %L1 V at t = %L2 s, beyond the %L3 V band. Consider a faster design, or shorter sessions.</source>
        <translation>A força fica abaixo da referência à medida que o músculo se cansa: pior erro %L1 V em t = %L2 s, além da faixa de %L3 V. Considere um projeto mais rápido, ou sessões mais curtas.</translation>
    </message>
    <message>
        <source>DANGER: as the PIC18F4520 firmware runs these gains, the controller asks for %L1 V, outside the D/A range %L2 .. %L3 V, and the firmware's code wraps around (first at t = %L4 s, %5 samples in all): the stimulator output jumps to the opposite end. Lower the gains or ask for a longer settling time.</source>
        <translation>PERIGO: como o firmware do PIC18F4520 executa estes ganhos, o controlador pede %L1 V, fora da faixa do D/A %L2 .. %L3 V, e o código do firmware dá a volta (primeiro em t = %L4 s, %5 amostras ao todo): a saída do estimulador salta para o extremo oposto. Reduza os ganhos ou peça um tempo de estabelecimento maior.</translation>
    </message>
    <message>
        <source>The firmware does not know the clinical output limit: it asks for up to %L1 V, above the %L2 V you allow (first at t = %L3 s, %4 samples in all). Only the stimulator's own limit holds the stimulus there, and meanwhile the integral winds up. Lower the gains or ask for a longer settling time.</source>
        <translation>O firmware não conhece o limite clínico de saída: ele pede até %L1 V, acima dos %L2 V que você permite (primeiro em t = %L3 s, %4 amostras ao todo). Só o limite do próprio estimulador segura o estímulo ali, e enquanto isso a integral acumula. Reduza os ganhos ou peça um tempo de estabelecimento maior.</translation>
    </message>
    <message>
        <source>As the firmware runs these gains, the force signal leaves the A/D range %L1 .. %L2 V for %3 samples: the controller no longer sees the force.</source>
        <translation>Como o firmware executa estes ganhos, o sinal de força sai da faixa do A/D %L1 .. %L2 V por %3 amostras: o controlador deixa de ver a força.</translation>
    </message>
    <message>
        <source>As the PIC18F4520 firmware runs these gains, the loop is unstable: the force grows without bound. Do not use these gains.</source>
        <translation>Como o firmware do PIC18F4520 executa estes ganhos, a malha é instável: a força cresce sem limite. Não use estes ganhos.</translation>
    </message>
    <message>
        <source>%1 = %L2 cannot be written in the firmware's %3 characters (a positive number as %.4e with a three-digit exponent): it cannot be sent to the stimulator.</source>
        <translation>%1 = %L2 não pode ser escrito nos %3 caracteres do firmware (um número positivo no formato %.4e com expoente de três dígitos): não pode ser enviado ao estimulador.</translation>
    </message>
    <message>
        <source>%1 = %L2 is beyond what the firmware's 32-bit float holds (about 1.2e-38 .. 3.4e38): the stimulator would run with %L3.</source>
        <translation>%1 = %L2 está além do que o float de 32 bits do firmware comporta (cerca de 1,2e-38 .. 3,4e38): o estimulador funcionaria com %L3.</translation>
    </message>
    <message>
        <source>That is the kick of the derivative on the error at the step, which the design assumes; the firmware takes the derivative on the measurement.</source>
        <translation>É o pico da derivada sobre o erro no degrau, que o projeto supõe; o firmware calcula a derivada sobre a medida.</translation>
    </message>
    <message>
        <source>The firmware's own run of these gains stays inside the range.</source>
        <translation>A execução destes ganhos pelo próprio firmware fica dentro da faixa.</translation>
    </message>
    <message>
        <source>As the PIC18F4520 firmware runs these gains, the controller asks for %L1 .. %L2 V.</source>
        <translation>Como o firmware do PIC18F4520 executa estes ganhos, o controlador pede %L1 .. %L2 V.</translation>
    </message>
    <message>
        <source>This simulation does not model the D/A: its controller asks for %L1 V at t = %L2 s, beyond the D/A range %L3 .. %L4 V.</source>
        <translation>Esta simulação não modela o D/A: seu controlador pede %L1 V em t = %L2 s, além da faixa do D/A %L3 .. %L4 V.</translation>
    </message>
    <message>
        <source>The firmware's loop could not be simulated (%1): nothing says what the stimulator would do.</source>
        <translation>A malha do firmware não pôde ser simulada (%1): nada indica o que o estimulador faria.</translation>
    </message>
    <message>
        <source>The firmware's loop could not be simulated for this plant: nothing says what the stimulator would do.</source>
        <translation>A malha do firmware não pôde ser simulada para esta planta: nada indica o que o estimulador faria.</translation>
    </message>
    <message>
        <source>β = %1 N·s is outside the range of measured patients (%2 to %3 N·s, Law &amp; Shields 2006); check the value and its unit.</source>
        <translation>β = %1 N·s está fora da faixa dos pacientes medidos (%2 a %3 N·s, Law &amp; Shields 2006); confira o valor e sua unidade.</translation>
    </message>
    <message>
        <source>ξ = %1 is outside the range of measured patients (%2 to %3, Law &amp; Shields 2006); check the value.</source>
        <translation>ξ = %1 está fora da faixa dos pacientes medidos (%2 a %3, Law &amp; Shields 2006); confira o valor.</translation>
    </message>
    <message>
        <source>ωn = %1 rad/s is outside the range of measured patients (%2 to %3 rad/s, Law &amp; Shields 2006); check the value and its unit (rad/s, not Hz).</source>
        <translation>ωn = %1 rad/s está fora da faixa dos pacientes medidos (%2 a %3 rad/s, Law &amp; Shields 2006); confira o valor e sua unidade (rad/s, não Hz).</translation>
    </message>
    <message>
        <source>The loop with this computation delay cannot be discretized.</source>
        <translation>A malha com este atraso de computação não pode ser discretizada.</translation>
    </message>
    <message>
        <source>A plant of the family cannot be run with this computation delay.</source>
        <translation>Uma planta da família não pode ser simulada com este atraso de computação.</translation>
    </message>
    <message>
        <source>The patient's plant cannot be run with this computation delay.</source>
        <translation>A planta do paciente não pode ser simulada com este atraso de computação.</translation>
    </message>
    <message>
        <source>The number of delay points must be between %1 and %2 (got %3).</source>
        <translation>O número de pontos de atraso deve estar entre %1 e %2 (recebido %3).</translation>
    </message>
    <message>
        <source>The longest delay of the sweep must be above 0 and at most %1 sampling periods (%2 s at Ts = %3 s; got %4 s).</source>
        <translation>O maior atraso da varredura deve ser maior que 0 e de no máximo %1 períodos de amostragem (%2 s com Ts = %3 s; recebido %4 s).</translation>
    </message>
    <message>
        <source>The jitter range must go from a delay of 0 s or more up to at most %1 s (%2 sampling periods), its upper end at or above its lower end (got %3 .. %4 s).</source>
        <translation>A faixa de jitter deve ir de um atraso de 0 s ou mais até no máximo %1 s (%2 períodos de amostragem), com o limite superior igual ou acima do inferior (recebido %3 .. %4 s).</translation>
    </message>
    <message>
        <source>The number of jitter levels must be between %1 and %2 (got %3).</source>
        <translation>O número de níveis de jitter deve estar entre %1 e %2 (recebido %3).</translation>
    </message>
    <message>
        <source>The number of jitter runs must be between 1 and %1 (got %2).</source>
        <translation>O número de simulações com jitter deve estar entre 1 e %1 (recebido %2).</translation>
    </message>
    <message>
        <source>The acceptance limits (settling tolerance, overshoot, steady-state error) must be 0 or more.</source>
        <translation>Os limites de aceitação (tolerância do tempo de estabelecimento, sobressinal, erro em regime permanente) devem ser 0 ou mais.</translation>
    </message>
    <message>
        <source>Jitter range: %1</source>
        <translation>Faixa de jitter: %1</translation>
    </message>
    <message>
        <source>settling within %1 s, overshoot at most %2 %</source>
        <translation>tempo de estabelecimento de até %1 s, sobressinal de no máximo %2 %</translation>
    </message>
    <message>
        <source>Even without computation delay the loop does not meet the specification (%1): the design, not the timing, has to change.</source>
        <translation>Mesmo sem atraso de computação a malha não atende à especificação (%1): é o projeto, e não a temporização, que precisa mudar.</translation>
    </message>
    <message>
        <source>The loop meets the specification (%1) for every delay studied, up to %2 µs (%3 sampling periods).</source>
        <translation>A malha atende à especificação (%1) em todos os atrasos estudados, até %2 µs (%3 períodos de amostragem).</translation>
    </message>
    <message>
        <source>the loop no longer settles</source>
        <translation>a malha não se estabelece mais</translation>
    </message>
    <message>
        <source>it settles in %1 s with %2 % overshoot</source>
        <translation>ela se estabelece em %1 s com %2 % de sobressinal</translation>
    </message>
    <message>
        <source>The loop meets the specification (%1) up to a computation delay of %2 µs (%3 sampling periods); at %4 µs %5.</source>
        <translation>A malha atende à especificação (%1) até um atraso de computação de %2 µs (%3 períodos de amostragem); com %4 µs %5.</translation>
    </message>
    <message>
        <source>With the controller's own delay, %1 µs, the loop does not meet the specification.</source>
        <translation>Com o atraso do próprio controlador, %1 µs, a malha não atende à especificação.</translation>
    </message>
    <message>
        <source>The controller's own delay, %1 µs, leaves %2 µs to spare.</source>
        <translation>O atraso do próprio controlador, %1 µs, deixa %2 µs de folga.</translation>
    </message>
    <message>
        <source>DANGER: %1 of the %2 runs with jitter diverged or never settled.</source>
        <translation>PERIGO: %1 das %2 simulações com jitter divergiram ou nunca se estabeleceram.</translation>
    </message>
    <message>
        <source>entered</source>
        <translation>informado</translation>
    </message>
    <message>
        <source>interrupt routine at %1 MHz</source>
        <translation>rotina de interrupção a %1 MHz</translation>
    </message>
    <message>
        <source>none</source>
        <translation>nenhum</translation>
    </message>
    <message>
        <source>The clock must be a positive number of MHz (got %1).</source>
        <translation>O clock deve ser um número positivo de MHz (recebido %1).</translation>
    </message>
    <message>
        <source>The A/D clock ADCON2 selects (Fosc/%1) gives TAD = %2 us at %3 MHz, below the data sheet's minimum of %4 us: the conversions are not accurate. Choose a larger divisor.</source>
        <translation>O clock do A/D que o ADCON2 seleciona (Fosc/%1) dá TAD = %2 µs a %3 MHz, abaixo do mínimo de %4 µs da folha de dados: as conversões não são exatas. Escolha um divisor maior.</translation>
    </message>
    <message>
        <source>The A/D clock ADCON2 selects (Fosc/%1) gives TAD = %2 us at %3 MHz, above the data sheet's maximum of %4 us. Choose a smaller divisor.</source>
        <translation>O clock do A/D que o ADCON2 seleciona (Fosc/%1) dá TAD = %2 µs a %3 MHz, acima do máximo de %4 µs da folha de dados. Escolha um divisor menor.</translation>
    </message>
    <message>
        <source>The A/D acquisition time ADCON2 selects (%1 TAD = %2 us) is shorter than the data sheet's %3 us: the sample does not settle.</source>
        <translation>O tempo de aquisição do A/D que o ADCON2 seleciona (%1 TAD = %2 µs) é menor que os %3 µs da folha de dados: a amostra não se estabiliza.</translation>
    </message>
    <message>
        <source>Interrupt latency</source>
        <translation>Latência da interrupção</translation>
    </message>
    <message>
        <source>Timer 0 flag and reload (65536 - N, twice)</source>
        <translation>Flag e recarga do Timer 0 (65536 - N, duas vezes)</translation>
    </message>
    <message>
        <source>Call of controlador_PID and its return</source>
        <translation>Chamada de controlador_PID e seu retorno</translation>
    </message>
    <message>
        <source>Float copies (previous sample, error, integral)</source>
        <translation>Cópias de float (amostra, erro e integral anteriores)</translation>
    </message>
    <message>
        <source>A/D acquisition (%1 TAD)</source>
        <translation>Aquisição do A/D (%1 TAD)</translation>
    </message>
    <message>
        <source>A/D conversion (11 TAD)</source>
        <translation>Conversão do A/D (11 TAD)</translation>
    </message>
    <message>
        <source>16-bit integer moves and offsets (A/D and D/A codes)</source>
        <translation>Cópias e deslocamentos de inteiros de 16 bits (códigos do A/D e do D/A)</translation>
    </message>
    <message>
        <source>Integer to float</source>
        <translation>Inteiro para float</translation>
    </message>
    <message>
        <source>Float multiply</source>
        <translation>Multiplicação em float</translation>
    </message>
    <message>
        <source>Float divide</source>
        <translation>Divisão em float</translation>
    </message>
    <message>
        <source>Float add</source>
        <translation>Soma em float</translation>
    </message>
    <message>
        <source>Float subtract</source>
        <translation>Subtração em float</translation>
    </message>
    <message>
        <source>Float to integer</source>
        <translation>Float para inteiro</translation>
    </message>
    <message>
        <source>Float routine calls (operands in, result out)</source>
        <translation>Chamadas das rotinas de float (operandos e resultado)</translation>
    </message>
    <message>
        <source>D/A write (PORTC, PORTD)</source>
        <translation>Escrita no D/A (PORTC, PORTD)</translation>
    </message>
    <message>
        <source>RB0 busy flag (set, clear)</source>
        <translation>Sinal de ocupado em RB0 (liga, desliga)</translation>
    </message>
    <message>
        <source>Return from interrupt (RETFIE)</source>
        <translation>Retorno da interrupção (RETFIE)</translation>
    </message>
    <message>
        <source>or the clock to %1 MHz</source>
        <translation>ou o clock para %1 MHz</translation>
    </message>
    <message>
        <source>no clock of the PIC18F4520 (at most %1 MHz) is fast enough</source>
        <translation>nenhum clock do PIC18F4520 (no máximo %1 MHz) é rápido o bastante</translation>
    </message>
    <message>
        <source>The interrupt routine takes up to %1 us (A/D %2 us, control law %3 us) but the sampling period is %4 us: the interrupt would overrun. Raise Ts to at least %5 us, %6 (to keep %7 % of the period idle).</source>
        <translation>A rotina de interrupção leva até %1 µs (A/D %2 µs, lei de controle %3 µs), mas o período de amostragem é %4 µs: a interrupção se sobreporia à seguinte. Aumente Ts para pelo menos %5 µs, %6 (para manter %7 % do período livre).</translation>
    </message>
    <message>
        <source>The interrupt routine takes %1 us of the %2 us sampling period (up to %3 us): only %4 % is left to the main program, no room for the serial link. Raise Ts to at least %5 us, %6.</source>
        <translation>A rotina de interrupção ocupa %1 µs dos %2 µs do período de amostragem (até %3 µs): só %4 % fica para o programa principal, sem folga para a comunicação serial. Aumente Ts para pelo menos %5 µs, %6.</translation>
    </message>
    <message>
        <source>no run settles</source>
        <translation>nenhuma simulação se estabelece</translation>
    </message>
    <message>
        <source>the settling time is %1 s at the median and %2 s at worst</source>
        <translation>o tempo de estabelecimento é %1 s na mediana e %2 s no pior caso</translation>
    </message>
    <message>
        <source>%1 of the runs do not settle; the others settle in %2 s at the median and %3 s at most</source>
        <translation>%1 das simulações não se estabelecem; as demais se estabelecem em %2 s na mediana e %3 s no máximo</translation>
    </message>
    <message>
        <source>With a delay drawn each sample between %1 and %2 µs, %3 % of %4 runs meet the specification; %5, the overshoot at most %6 %.</source>
        <translation>Com um atraso sorteado a cada amostra entre %1 e %2 µs, %3 % de %4 simulações atendem à especificação; %5, o sobressinal no máximo %6 %.</translation>
    </message>
    <message>
        <source>the sampling time and the duration must be above 0 s</source>
        <translation>o tempo de amostragem e a duração devem ser maiores que 0 s</translation>
    </message>
    <message>
        <source>the duration is more than 10 million sampling periods</source>
        <translation>a duração passa de 10 milhões de períodos de amostragem</translation>
    </message>
    <message>
        <source>the setpoint must be a number</source>
        <translation>a referência deve ser um número</translation>
    </message>
    <message>
        <source>the gains must be finite</source>
        <translation>os ganhos devem ser finitos</translation>
    </message>
    <message>
        <source>in frequency modulation the fixed pulse (%1 us at %2 mA) must be above the recruitment threshold</source>
        <translation>na modulação em frequência o pulso fixo (%1 us a %2 mA) deve estar acima do limiar de recrutamento</translation>
    </message>
    <message>
        <source>the muscle model cannot be realized</source>
        <translation>o modelo do músculo não pode ser realizado</translation>
    </message>
    <message>
        <source>The recording has %1 samples; at least %2 are needed to fit the recruitment curve.</source>
        <translation>A gravação tem %1 amostras; são necessárias pelo menos %2 para ajustar a curva de recrutamento.</translation>
    </message>
    <message>
        <source>Row %1 has a negative or non-numeric pulse width or force.</source>
        <translation>A linha %1 tem largura de pulso ou força negativa ou não numérica.</translation>
    </message>
    <message>
        <source>The force never rises above the noise (at most %1 N, noise %2 N): the pulse width never reached the recruitment threshold. The largest pulse width was %3 us; record up to a larger one, within the patient's limits.</source>
        <translation>A força nunca sobe acima do ruído (no máximo %1 N, ruído %2 N): a largura de pulso nunca atingiu o limiar de recrutamento. A maior largura de pulso foi %3 us; grave até uma maior, dentro dos limites do paciente.</translation>
    </message>
    <message>
        <source>The recording starts above the recruitment threshold: the muscle already gives force at the smallest pulse width, %1 us, so the threshold cannot be placed. Start the ramp from a pulse width that gives no force.</source>
        <translation>A gravação começa acima do limiar de recrutamento: o músculo já produz força na menor largura de pulso, %1 us, e o limiar não pode ser situado. Comece a rampa de uma largura de pulso que não produza força.</translation>
    </message>
    <message>
        <source>The force never reaches its plateau: it still grows at the largest pulse width, %1 us (the fit would put saturation at %2 us). Continue the ramp to a larger pulse width, within the patient's limits, and hold it.</source>
        <translation>A força nunca atinge o platô: ainda cresce na maior largura de pulso, %1 us (o ajuste poria a saturação em %2 us). Continue a rampa até uma largura de pulso maior, dentro dos limites do paciente, e mantenha-a.</translation>
    </message>
    <message>
        <source>the stimulator's input range must have its maximum above its minimum (%1 .. %2 V)</source>
        <translation>a faixa de entrada do estimulador deve ter o máximo acima do mínimo (%1 .. %2 V)</translation>
    </message>
    <message>
        <source>pulse width range [us]</source>
        <translation>faixa de largura de pulso [us]</translation>
    </message>
    <message>
        <source>current range [mA]</source>
        <translation>faixa de corrente [mA]</translation>
    </message>
    <message>
        <source>frequency range [Hz]</source>
        <translation>faixa de frequência [Hz]</translation>
    </message>
    <message>
        <source>the %1 must be above 0 with its maximum at or above its minimum (%2 .. %3)</source>
        <translation>a %1 deve ser maior que 0, com o máximo igual ou acima do mínimo (%2 .. %3)</translation>
    </message>
    <message>
        <source>the fixed pulse width, current and frequency must be above 0</source>
        <translation>a largura de pulso, a corrente e a frequência fixas devem ser maiores que 0</translation>
    </message>
    <message>
        <source>the fixed pulse width %1 us is outside the stimulator's %2 .. %3 us</source>
        <translation>a largura de pulso fixa de %1 us está fora da faixa do estimulador, %2 .. %3 us</translation>
    </message>
    <message>
        <source>the fixed current %1 mA is outside the stimulator's %2 .. %3 mA</source>
        <translation>a corrente fixa de %1 mA está fora da faixa do estimulador, %2 .. %3 mA</translation>
    </message>
    <message>
        <source>the fixed frequency %1 Hz is outside the stimulator's %2 .. %3 Hz</source>
        <translation>a frequência fixa de %1 Hz está fora da faixa do estimulador, %2 .. %3 Hz</translation>
    </message>
    <message>
        <source>the interphase gap must be 0 us or more</source>
        <translation>o intervalo interfase deve ser de 0 us ou mais</translation>
    </message>
    <message>
        <source>a pulse of %1 us does not fit in the %2 us between pulses</source>
        <translation>um pulso de %1 us não cabe nos %2 us entre pulsos</translation>
    </message>
    <message>
        <source>the recruitment curve needs 0 &lt;= threshold &lt; saturation (%1 .. %2 uC)</source>
        <translation>a curva de recrutamento exige 0 &lt;= limiar &lt; saturação (%1 .. %2 uC)</translation>
    </message>
    <message>
        <source>the plateau force must be above 0 N</source>
        <translation>a força de platô deve ser maior que 0 N</translation>
    </message>
    <message>
        <source>every limit of the safety envelope, the electrode area and the load must be above 0</source>
        <translation>todos os limites do envelope de segurança, a área do eletrodo e a carga devem ser maiores que 0</translation>
    </message>
    <message>
        <source>pulse width</source>
        <translation>largura de pulso</translation>
    </message>
    <message>
        <source>current</source>
        <translation>corrente</translation>
    </message>
    <message>
        <source>frequency</source>
        <translation>frequência</translation>
    </message>
    <message>
        <source>charge per phase</source>
        <translation>carga por fase</translation>
    </message>
    <message>
        <source>charge density</source>
        <translation>densidade de carga</translation>
    </message>
    <message>
        <source>energy per pulse</source>
        <translation>energia por pulso</translation>
    </message>
    <message>
        <source>%1 %2 %3 exceeds its limit of %4 %3 by %5 %3 (%6 %)</source>
        <translation>%1 de %2 %3 excede o limite de %4 %3 em %5 %3 (%6 %)</translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation>Cancelado.</translation>
    </message>
    <message>
        <source>the largest energy per pulse %1 mJ is above the %2 mJ that IEC 60601-2-10 allows; it can be lowered, never raised</source>
        <translation>a maior energia por pulso, %1 mJ, está acima dos %2 mJ que a IEC 60601-2-10 permite; ela pode ser reduzida, nunca aumentada</translation>
    </message>
    <message>
        <source>threshold</source>
        <translation>limiar</translation>
    </message>
    <message>
        <source>saturation</source>
        <translation>saturação</translation>
    </message>
    <message>
        <source>plateau</source>
        <translation>platô</translation>
    </message>
    <message>
        <source>A patient's recruitment curve of the family is invalid (%1): narrow the curve's spreads.</source>
        <translation>A curva de recrutamento de um paciente da família é inválida (%1): reduza as dispersões da curva.</translation>
    </message>
    <message>
        <source>The recruitment curve's spread is modelled for the piecewise-linear curve only; set the curve's shape to piecewise linear, or its spreads to 0 %.</source>
        <translation>A dispersão da curva de recrutamento é modelada apenas para a curva linear por partes; use a forma linear por partes, ou dispersões de 0 %.</translation>
    </message>
    <message>
        <source>The nominal patient's beta must be above 0.</source>
        <translation>O beta do paciente nominal deve ser maior que 0.</translation>
    </message>
    <message>
        <source>In frequency modulation the fixed pulse must be above the nominal recruitment threshold.</source>
        <translation>Na modulação em frequência, o pulso fixo deve estar acima do limiar de recrutamento nominal.</translation>
    </message>
    <message>
        <source>The recruitment curve's spreads must be from 0 to below 100 % (got %L1 %).</source>
        <translation>As dispersões da curva de recrutamento devem ir de 0 a menos de 100 % (recebido %L1 %).</translation>
    </message>
    <message>
        <source>DANGER: %1 of %2 patients never come within %L3 % of the setpoint in the %L4 s run: force is lost where the patient's recruitment threshold lies above the curve the controller linearizes with (a residual deadband the integrator must cross), or at the patient's plateau. Identify this patient's recruitment curve before stimulating.</source>
        <translation>PERIGO: %1 de %2 pacientes nunca chegam a %L3 % da referência nos %L4 s simulados: a força se perde onde o limiar de recrutamento do paciente fica acima da curva com que o controlador lineariza (uma zona morta residual que o integrador precisa vencer), ou no platô do paciente. Identifique a curva de recrutamento deste paciente antes de estimular.</translation>
    </message>
    <message>
        <source>DANGER: %1 of %2 patients never come within %L3 % of the setpoint in the %L4 s run.</source>
        <translation>PERIGO: %1 de %2 pacientes nunca chegam a %L3 % da referência nos %L4 s simulados.</translation>
    </message>
</context>
<context>
    <name>rehab::io</name>
    <message>
        <source>Line %1 of the CSV has a cell that is not a finite number: "%2".</source>
        <translation>A linha %1 do CSV tem uma célula que não é um número finito: "%2".</translation>
    </message>
    <message>
        <source>The CSV has %1 columns; at least %2 are needed.</source>
        <translation>O CSV tem %1 colunas; são necessárias pelo menos %2.</translation>
    </message>
    <message>
        <source>Line %1 of the CSV has %2 columns where the first data line has %3.</source>
        <translation>A linha %1 do CSV tem %2 colunas, enquanto a primeira linha de dados tem %3.</translation>
    </message>
    <message>
        <source>The CSV has no data rows.</source>
        <translation>O CSV não tem linhas de dados.</translation>
    </message>
    <message>
        <source>Cannot open %1: %2.</source>
        <translation>Não foi possível abrir %1: %2.</translation>
    </message>
    <message>
        <source>%1 is larger than 512 MiB; split the recording.</source>
        <translation>%1 é maior que 512 MiB; divida o registro.</translation>
    </message>
    <message>
        <source>Cannot write %1: %2.</source>
        <translation>Não é possível gravar %1: %2.</translation>
    </message>
    <message>
        <source>Cannot save %1: %2.</source>
        <translation>Não foi possível salvar %1: %2.</translation>
    </message>
    <message>
        <source>This is not a patient file: the JSON is malformed (%1 at byte %2).</source>
        <translation>Este não é um arquivo de paciente: o JSON está malformado (%1 no byte %2).</translation>
    </message>
    <message>
        <source>This is not a patient file of Rehab Control Workbench (no "format": "%1").</source>
        <translation>Este não é um arquivo de paciente do Rehab Control Workbench (sem "format": "%1").</translation>
    </message>
    <message>
        <source>This patient file was written by a newer version of Rehab Control Workbench (file format %1; this version reads up to %2). Update the program to open it.</source>
        <translation>Este arquivo de paciente foi gravado por uma versão mais nova do Rehab Control Workbench (formato %1; esta versão lê até o %2). Atualize o programa para abri-lo.</translation>
    </message>
    <message>
        <source>This patient file has no valid format version.</source>
        <translation>Este arquivo de paciente não tem uma versão de formato válida.</translation>
    </message>
    <message>
        <source>The patient file has no number for "%1".</source>
        <translation>O arquivo de paciente não tem um número para "%1".</translation>
    </message>
    <message>
        <source>The patient file holds invalid parameters: %1</source>
        <translation>O arquivo de paciente contém parâmetros inválidos: %1</translation>
    </message>
    <message>
        <source>Cannot open the patient file %1: %2.</source>
        <translation>Não foi possível abrir o arquivo de paciente %1: %2.</translation>
    </message>
    <message>
        <source>%1 is too large to be a patient file.</source>
        <translation>%1 é grande demais para ser um arquivo de paciente.</translation>
    </message>
    <message>
        <source>Not a chair file: the JSON is invalid (%1).</source>
        <translation>Não é um arquivo de cadeira: o JSON é inválido (%1).</translation>
    </message>
    <message>
        <source>Not a chair file: "format" must be "%1".</source>
        <translation>Não é um arquivo de cadeira: "format" deve ser "%1".</translation>
    </message>
    <message>
        <source>The chair file has no valid "version".</source>
        <translation>O arquivo de cadeira não tem "version" válida.</translation>
    </message>
    <message>
        <source>The chair file is version %1; this workbench reads up to version %2. Update the workbench.</source>
        <translation>O arquivo de cadeira é da versão %1; esta bancada lê até a versão %2. Atualize a bancada.</translation>
    </message>
    <message>
        <source>The chair file has an unknown parameter "%1".</source>
        <translation>O arquivo de cadeira tem um parâmetro desconhecido "%1".</translation>
    </message>
    <message>
        <source>The chair file's parameter "%1" is not a number.</source>
        <translation>O parâmetro "%1" do arquivo de cadeira não é um número.</translation>
    </message>
    <message>
        <source>The chair file's %1 = %2 is outside %3 .. %4 %5.</source>
        <translation>No arquivo de cadeira, %1 = %2 está fora de %3 .. %4 %5.</translation>
    </message>
    <message>
        <source>The chair file's sip-and-puff parameters are inconsistent: %1</source>
        <translation>Os parâmetros de sopro e sucção do arquivo de cadeira são inconsistentes: %1</translation>
    </message>
    <message>
        <source>Cannot read the chair file %1: %2.</source>
        <translation>Não foi possível ler o arquivo de cadeira %1: %2.</translation>
    </message>
    <message>
        <source>Cannot write the chair file %1: %2.</source>
        <translation>Não foi possível gravar o arquivo de cadeira %1: %2.</translation>
    </message>
    <message>
        <source>The chair file's motor "%1" needs a positive gain (rad/s per V) and time constant (s).</source>
        <translation>O motor "%1" do arquivo da cadeira precisa de ganho (rad/s por V) e constante de tempo (s) positivos.</translation>
    </message>
    <message>
        <source>The chair file's controller of motor "%1" must be "p", "pi" or "pid".</source>
        <translation>O controlador do motor "%1" do arquivo da cadeira deve ser "p", "pi" ou "pid".</translation>
    </message>
    <message>
        <source>The chair file's "turn_while_moving" must be true or false.</source>
        <translation>O "turn_while_moving" do arquivo da cadeira deve ser true ou false.</translation>
    </message>
    <message>
        <source>The flow recording has fewer than two samples.</source>
        <translation>O registro de fluxo tem menos de duas amostras.</translation>
    </message>
    <message>
        <source>The time column of the flow recording must increase on every row (data row %1 does not).</source>
        <translation>A coluna de tempo do registro de fluxo deve crescer a cada linha (a linha de dados %1 não cresce).</translation>
    </message>
    <message>
        <source>The time and flow columns have different lengths.</source>
        <translation>As colunas de tempo e de fluxo têm comprimentos diferentes.</translation>
    </message>
    <message>
        <source>The patient file has no valid "%1" (expected [low, high] in volts, low below high).</source>
        <translation>O arquivo de paciente não tem um "%1" válido (esperado: [mínimo, máximo] em volts, o mínimo abaixo do máximo).</translation>
    </message>
    <message>
        <source>The patient file's microcontroller clock must be above 0 MHz (got %1).</source>
        <translation>O clock do microcontrolador no arquivo de paciente deve ser maior que 0 MHz (valor: %1).</translation>
    </message>
    <message>
        <source>The patient file's sizing precision must be above 0 (got %1).</source>
        <translation>A precisão de dimensionamento no arquivo de paciente deve ser maior que 0 (valor: %1).</translation>
    </message>
    <message>
        <source>The patient file holds invalid specifications: %1</source>
        <translation>O arquivo de paciente contém especificações inválidas: %1</translation>
    </message>
    <message>
        <source>The patient file has no valid "%1" (expected %2).</source>
        <translation>O arquivo de paciente não tem um "%1" válido (esperado: %2).</translation>
    </message>
    <message>
        <source>an object or null</source>
        <translation>um objeto ou null</translation>
    </message>
    <message>
        <source>The patient file's simulated time must be above 0 s (got %1).</source>
        <translation>O tempo simulado no arquivo de paciente deve ser maior que 0 s (valor: %1).</translation>
    </message>
    <message>
        <source>The patient file's settling band must be a fraction above 0 and below 1 (got %1).</source>
        <translation>A faixa de estabelecimento no arquivo de paciente deve ser uma fração maior que 0 e menor que 1 (valor: %1).</translation>
    </message>
    <message>
        <source>The patient file's rise-time levels must satisfy 0 &lt;= low &lt; high &lt;= 1 (got %1 and %2).</source>
        <translation>Os níveis do tempo de subida no arquivo de paciente devem satisfazer 0 &lt;= inferior &lt; superior &lt;= 1 (valores: %1 e %2).</translation>
    </message>
    <message>
        <source>The patient file's output limit must be above 0 V (got %1).</source>
        <translation>O limite de saída no arquivo de paciente deve ser maior que 0 V (valor: %1).</translation>
    </message>
    <message>
        <source>The patient file's computation delay must be 0 s or more (got %1).</source>
        <translation>O atraso de computação do arquivo do paciente deve ser de 0 s ou mais (recebido %1).</translation>
    </message>
    <message>
        <source>%1 would take up to %2 MB (%3 rows), and its folder has %4 MB free: shorten the duration, lengthen the sampling period or write the CSV to a disk with more room.</source>
        <translation>%1 ocuparia até %2 MB (%3 linhas), e a sua pasta tem %4 MB livres: encurte a duração, aumente o período de amostragem ou grave o CSV num disco com mais espaço.</translation>
    </message>
    <message>
        <source>The chair file's computation delay of motor "%1": %2</source>
        <translation>O atraso de computação do motor "%1" no arquivo da cadeira: %2</translation>
    </message>
    <message>
        <source>There is no simulated response to export; fix the chair's parameters first.</source>
        <translation>Não há resposta simulada para exportar; corrija primeiro os parâmetros da cadeira.</translation>
    </message>
    <message>
        <source>The linear and angular responses were simulated over different times; simulate them again.</source>
        <translation>As respostas linear e angular foram simuladas em tempos diferentes; simule-as de novo.</translation>
    </message>
    <message>
        <source>The patient file has no valid "%1.%2" (expected [low, high]).</source>
        <translation>O arquivo do paciente não tem um "%1.%2" válido (esperado [mínimo, máximo]).</translation>
    </message>
    <message>
        <source>The patient file's stimulation settings are invalid: %1</source>
        <translation>As configurações de estimulação do arquivo do paciente são inválidas: %1</translation>
    </message>
    <message>
        <source>The flow recording needs a "t_s" column and a "flow" or "pressure_hpa" column (found: %1).</source>
        <translation>O registro de fluxo precisa de uma coluna "t_s" e de uma coluna "flow" ou "pressure_hpa" (encontradas: %1).</translation>
    </message>
    <message>
        <source>The chair file's profile %1 is not an object.</source>
        <translation>O perfil %1 do arquivo da cadeira não é um objeto.</translation>
    </message>
    <message>
        <source>The chair file's profile %1 has no "name".</source>
        <translation>O perfil %1 do arquivo da cadeira não tem "name".</translation>
    </message>
    <message>
        <source>The chair file's profile "%1": "%2" is not a number.</source>
        <translation>Perfil "%1" do arquivo da cadeira: "%2" não é um número.</translation>
    </message>
    <message>
        <source>The chair file's profile "%1": "turn_while_moving" must be true or false.</source>
        <translation>Perfil "%1" do arquivo da cadeira: "turn_while_moving" deve ser true ou false.</translation>
    </message>
    <message>
        <source>The chair file's profile "%1" has an unknown field "%2".</source>
        <translation>O perfil "%1" do arquivo da cadeira tem um campo desconhecido "%2".</translation>
    </message>
    <message>
        <source>The chair file (version 3) needs "profiles": a list of 1 to %1 driving profiles.</source>
        <translation>O arquivo da cadeira (versão 3) precisa de "profiles": uma lista de 1 a %1 perfis de condução.</translation>
    </message>
    <message>
        <source>The chair file's "%1" must be the name of one of its profiles.</source>
        <translation>"%1" do arquivo da cadeira deve ser o nome de um dos seus perfis.</translation>
    </message>
    <message>
        <source>The chair file's driving profiles: %1</source>
        <translation>Perfis de condução do arquivo da cadeira: %1</translation>
    </message>
</context>
<context>
    <name>rehab::io::FieldReader</name>
    <message>
        <source>a number</source>
        <translation>um número</translation>
    </message>
    <message>
        <source>a whole number from %1 to %2</source>
        <translation>um número inteiro de %1 a %2</translation>
    </message>
    <message>
        <source>true or false</source>
        <translation>true ou false</translation>
    </message>
    <message>
        <source>an object</source>
        <translation>um objeto</translation>
    </message>
    <message>
        <source>The patient file has no valid "%1" (expected %2).</source>
        <translation>O arquivo de paciente não tem um "%1" válido (esperado: %2).</translation>
    </message>
</context>
<context>
    <name>rehab::wheelchair</name>
    <message>
        <source>The command list is empty; write it as forward@0,left@3,stop@5.</source>
        <translation>A lista de comandos está vazia; escreva-a como forward@0,left@3,stop@5.</translation>
    </message>
    <message>
        <source>"%1" is not COMMAND@SECONDS with COMMAND one of stop, forward, backward, left, right and SECONDS &gt;= 0.</source>
        <translation>"%1" não é COMANDO@SEGUNDOS, com COMANDO um de stop, forward, backward, left, right e SEGUNDOS &gt;= 0.</translation>
    </message>
    <message>
        <source>The command times must not decrease ("%1" comes after %2 s).</source>
        <translation>Os tempos dos comandos não podem diminuir ("%1" vem depois de %2 s).</translation>
    </message>
    <message>
        <source>The control period must be between 0 and 0.1 s (the paper's DSP runs at 1 ms).</source>
        <translation>O período de controle deve estar entre 0 e 0,1 s (o DSP do artigo roda a 1 ms).</translation>
    </message>
    <message>
        <source>The simulated duration must be between 0 and 3600 s.</source>
        <translation>A duração simulada deve estar entre 0 e 3600 s.</translation>
    </message>
    <message>
        <source>The simulation would take more than 20 million steps: shorten it or use a longer period.</source>
        <translation>A simulação levaria mais de 20 milhões de passos: encurte-a ou use um período maior.</translation>
    </message>
    <message>
        <source>The trace spacing must be at least 0 s.</source>
        <translation>O espaçamento do registro deve ser de pelo menos 0 s.</translation>
    </message>
    <message>
        <source>The cruise speed, reverse speed and turn rate must be at least 0.</source>
        <translation>A velocidade de cruzeiro, a velocidade de ré e a taxa de giro devem ser pelo menos 0.</translation>
    </message>
    <message>
        <source>The speed-loop gains must be finite numbers.</source>
        <translation>Os ganhos da malha de velocidade devem ser números finitos.</translation>
    </message>
    <message>
        <source>The simulation diverged at t = %1 s: the speed-loop gains are unstable.</source>
        <translation>A simulação divergiu em t = %1 s: os ganhos da malha de velocidade são instáveis.</translation>
    </message>
    <message>
        <source>The time, voltage and speed columns have different lengths.</source>
        <translation>As colunas de tempo, tensão e velocidade têm comprimentos diferentes.</translation>
    </message>
    <message>
        <source>The record is too short (%1 samples): record at least %2 samples covering the step and the settled speed.</source>
        <translation>O registro é curto demais (%1 amostras): registre pelo menos %2 amostras cobrindo o degrau e a velocidade estabilizada.</translation>
    </message>
    <message>
        <source>Row %1 has a value that is not a finite number.</source>
        <translation>A linha %1 tem um valor que não é um número finito.</translation>
    </message>
    <message>
        <source>The time column must increase on every row (row %1 does not).</source>
        <translation>A coluna de tempo deve crescer em todas as linhas (a linha %1 não cresce).</translation>
    </message>
    <message>
        <source>The samples are not equally spaced (row %1: %2 s instead of %3 s): resample the record at a constant rate first.</source>
        <translation>As amostras não são igualmente espaçadas (linha %1: %2 s em vez de %3 s): primeiro reamostre o registro a uma taxa constante.</translation>
    </message>
    <message>
        <source>The filter cut-off must be a positive frequency in Hz (or 0 for no filter).</source>
        <translation>A frequência de corte do filtro deve ser uma frequência positiva em Hz (ou 0 para não filtrar).</translation>
    </message>
    <message>
        <source>The filter cut-off %1 Hz is not below half the sampling rate (%2 Hz): lower it, or use 0 to skip the filter.</source>
        <translation>A frequência de corte de %1 Hz não está abaixo da metade da taxa de amostragem (%2 Hz): diminua-a, ou use 0 para não filtrar.</translation>
    </message>
    <message>
        <source>The input voltage is constant: the record has no step to identify from.</source>
        <translation>A tensão de entrada é constante: o registro não tem degrau a partir do qual identificar.</translation>
    </message>
    <message>
        <source>The step comes too close to the end of the record (%1 samples after it): record the response until the speed settles.</source>
        <translation>O degrau está perto demais do fim do registro (%1 amostras depois dele): registre a resposta até a velocidade estabilizar.</translation>
    </message>
    <message>
        <source>The measured speed is constant: the motor did not respond (check the wiring and the column order: time, voltage, speed).</source>
        <translation>A velocidade medida é constante: o motor não respondeu (verifique a ligação e a ordem das colunas: tempo, tensão, velocidade).</translation>
    </message>
    <message>
        <source>The response does not look like a stable first-order step (ARX pole a = %1): check that the record is a single voltage step with the speed settling afterwards.</source>
        <translation>A resposta não parece um degrau estável de primeira ordem (polo ARX a = %1): verifique se o registro é um único degrau de tensão com a velocidade estabilizando depois.</translation>
    </message>
    <message>
        <source>The record ends %1 s after the step, less than 3 time constants (T = %2 s): the gain is extrapolated; record longer.</source>
        <translation>O registro termina %1 s após o degrau, menos de 3 constantes de tempo (T = %2 s): o ganho é extrapolado; registre por mais tempo.</translation>
    </message>
    <message>
        <source>The time constant (%1 s) is close to the sampling period (%2 s): sample faster.</source>
        <translation>A constante de tempo (%1 s) está próxima do período de amostragem (%2 s): amostre mais rápido.</translation>
    </message>
    <message>
        <source>The motor's bandwidth is close to the filter cut-off (%1 Hz): raise the cut-off.</source>
        <translation>A banda passante do motor está próxima da frequência de corte do filtro (%1 Hz): aumente a frequência de corte.</translation>
    </message>
    <message>
        <source>The fit is poor (NRMSE %1 %): the motor may not be first order, or the record is noisy.</source>
        <translation>O ajuste é ruim (NRMSE %1 %): o motor pode não ser de primeira ordem, ou o registro tem muito ruído.</translation>
    </message>
    <message>
        <source>The wheel radius must be positive (in metres, e.g. 0.17).</source>
        <translation>O raio da roda deve ser positivo (em metros, por exemplo 0,17).</translation>
    </message>
    <message>
        <source>The distance between the wheels must be positive (in metres, e.g. 0.56).</source>
        <translation>A distância entre as rodas deve ser positiva (em metros, por exemplo 0,56).</translation>
    </message>
    <message>
        <source>The gear ratio must be positive (motor turns per wheel turn).</source>
        <translation>A relação de redução deve ser positiva (voltas do motor por volta da roda).</translation>
    </message>
    <message>
        <source>A motor time constant must be positive (in seconds).</source>
        <translation>A constante de tempo de um motor deve ser positiva (em segundos).</translation>
    </message>
    <message>
        <source>A motor gain must be positive (rad/s per volt).</source>
        <translation>O ganho de um motor deve ser positivo (rad/s por volt).</translation>
    </message>
    <message>
        <source>The PWM voltage limit must be positive.</source>
        <translation>O limite de tensão do PWM deve ser positivo.</translation>
    </message>
    <message>
        <source>The speed and turn-rate limits must be positive.</source>
        <translation>Os limites de velocidade e de taxa de giro devem ser positivos.</translation>
    </message>
    <message>
        <source>The acceleration limits must be positive.</source>
        <translation>Os limites de aceleração devem ser positivos.</translation>
    </message>
    <message>
        <source>The full scale of the flow sensor must be positive.</source>
        <translation>O fundo de escala do sensor de fluxo deve ser positivo.</translation>
    </message>
    <message>
        <source>The threshold must be a fraction of the full scale between 0 and 1 (default 0.2).</source>
        <translation>O limiar deve ser uma fração do fundo de escala entre 0 e 1 (padrão 0,2).</translation>
    </message>
    <message>
        <source>The hysteresis must be at least 0 and below the threshold (default 0.05).</source>
        <translation>A histerese deve ser pelo menos 0 e abaixo do limiar (padrão 0,05).</translation>
    </message>
    <message>
        <source>The window tolerance must be positive (default 0.2 s).</source>
        <translation>A tolerância das janelas deve ser positiva (padrão 0,2 s).</translation>
    </message>
    <message>
        <source>The pulse windows must increase: short &lt; medium &lt; long (default 0.5, 1.0, 1.5 s).</source>
        <translation>As janelas de pulso devem crescer: curta &lt; média &lt; longa (padrão 0,5; 1,0; 1,5 s).</translation>
    </message>
    <message>
        <source>With a tolerance of %1 s the windows %2, %3 and %4 s overlap or start at 0: use a smaller tolerance or spread the windows.</source>
        <translation>Com uma tolerância de %1 s as janelas de %2, %3 e %4 s se sobrepõem ou começam em 0: use uma tolerância menor ou afaste as janelas.</translation>
    </message>
    <message>
        <source>The minimum gap must be at least 0 and shorter than the shortest pulse.</source>
        <translation>O intervalo mínimo deve ser pelo menos 0 e menor que o pulso mais curto.</translation>
    </message>
    <message>
        <source>The baseline time constant must be at least 0 s (0 turns drift tracking off).</source>
        <translation>A constante de tempo da linha de base deve ser de pelo menos 0 s (0 desliga o acompanhamento da deriva).</translation>
    </message>
    <message>
        <source>The time and flow columns have different lengths.</source>
        <translation>As colunas de tempo e de fluxo têm comprimentos diferentes.</translation>
    </message>
    <message>
        <source>The flow recording has fewer than two samples.</source>
        <translation>O registro de fluxo tem menos de duas amostras.</translation>
    </message>
    <message>
        <source>Row %1 of the flow recording is not a finite number.</source>
        <translation>A linha %1 do registro de fluxo não é um número finito.</translation>
    </message>
    <message>
        <source>The speed loop's sampling period must be between 0 and 0.1 s.</source>
        <translation>O período de amostragem da malha de velocidade deve estar entre 0 e 0,1 s.</translation>
    </message>
    <message>
        <source>The motor model needs a positive gain and time constant.</source>
        <translation>O modelo do motor precisa de ganho e constante de tempo positivos.</translation>
    </message>
    <message>
        <source>The step needs a finite size, a positive PWM limit and at most 2 million samples.</source>
        <translation>O degrau precisa de amplitude finita, limite de PWM positivo e no máximo 2 milhões de amostras.</translation>
    </message>
    <message>
        <source>The flow sampling rate must be between 1 and 10000 Hz (the sensor's ADC: 100 Hz).</source>
        <translation>A taxa de amostragem do fluxo deve estar entre 1 e 10000 Hz (o ADC do sensor: 100 Hz).</translation>
    </message>
    <message>
        <source>The pulse height (%1 of the full scale) must be above the threshold (%2) and at most 1, or the decoder never sees the pulses.</source>
        <translation>A altura do pulso (%1 do fundo de escala) deve ficar acima do limiar (%2) e ser no máximo 1; senão o decodificador nunca vê os pulsos.</translation>
    </message>
    <message>
        <source>The rise and fall time of a pulse must be at least 0 and under half the short window.</source>
        <translation>O tempo de subida e de descida de um pulso deve ser pelo menos 0 e menor que metade da janela curta.</translation>
    </message>
    <message>
        <source>The noise must be at least 0 and below the full scale.</source>
        <translation>O ruído deve ser pelo menos 0 e menor que o fundo de escala.</translation>
    </message>
    <message>
        <source>The time recorded after the last pulse must be between 0 and %1 s.</source>
        <translation>O tempo registrado após o último pulso deve ficar entre 0 e %1 s.</translation>
    </message>
    <message>
        <source>%1 at %2 s comes too soon: the pulse before it and the decoder's gap end at %3 s.</source>
        <translation>%1 em %2 s vem cedo demais: o pulso anterior e o intervalo do decodificador só terminam em %3 s.</translation>
    </message>
    <message>
        <source>The recording would last %1 s; keep it under %2 s.</source>
        <translation>O registro duraria %1 s; mantenha-o abaixo de %2 s.</translation>
    </message>
    <message>
        <source>The recording has %1 samples; at least %2 are needed.</source>
        <translation>A gravação tem %1 amostras; são necessárias pelo menos %2.</translation>
    </message>
    <message>
        <source>The wheel speeds need the chair's wheel radius and track width; set them first.</source>
        <translation>As velocidades das rodas precisam do raio das rodas e da distância entre elas; defina-os primeiro.</translation>
    </message>
    <message>
        <source>The chair does not move in this recording (|V| and |W| stay below %1). Record a forward, backward, left or right command from rest.</source>
        <translation>A cadeira não se move nesta gravação (|V| e |W| ficam abaixo de %1). Grave um comando para frente, para trás, à esquerda ou à direita a partir do repouso.</translation>
    </message>
    <message>
        <source>There is no simulated response to compare with; fix the chair's parameters first.</source>
        <translation>Não há resposta simulada para comparar; corrija primeiro os parâmetros da cadeira.</translation>
    </message>
    <message>
        <source>The recording is empty.</source>
        <translation>A gravação está vazia.</translation>
    </message>
    <message>
        <source>The recording (%1 .. %2 s) and the simulation (%3 .. %4 s) share %5 samples; at least %6 are needed: lengthen the simulated duration, or check that t is in seconds from the command.</source>
        <translation>A gravação (%1 .. %2 s) e a simulação (%3 .. %4 s) têm %5 amostras em comum; são necessárias pelo menos %6: aumente a duração simulada ou verifique se t está em segundos a partir do comando.</translation>
    </message>
    <message>
        <source>Choose a moving command (forward, backward, left or right) for the motion response.</source>
        <translation>Escolha um comando de movimento (frente, ré, esquerda ou direita) para a resposta de movimento.</translation>
    </message>
    <message>
        <source>Default chair</source>
        <translation>Cadeira padrão</translation>
    </message>
    <message>
        <source>forward</source>
        <translation>frente</translation>
    </message>
    <message>
        <source>backward</source>
        <translation>ré</translation>
    </message>
    <message>
        <source>left</source>
        <translation>esquerda</translation>
    </message>
    <message>
        <source>right</source>
        <translation>direita</translation>
    </message>
    <message>
        <source>stop</source>
        <translation>parar</translation>
    </message>
    <message>
        <source>The speed loop's sampling period must be positive: the margins are of the digital loop.</source>
        <translation>O período de amostragem da malha de velocidade deve ser positivo: as margens são da malha digital.</translation>
    </message>
    <message>
        <source>The plant must be a continuous, strictly proper transfer function.</source>
        <translation>A planta deve ser uma função de transferência contínua e estritamente própria.</translation>
    </message>
    <message>
        <source>The plant cannot be discretized at Ts = %1 s with a computation delay of %2 s.</source>
        <translation>A planta não pode ser discretizada com Ts = %1 s e um atraso de computação de %2 s.</translation>
    </message>
    <message>
        <source>The DSP's clock must be a positive number of MHz, at most %1 MHz (got %2).</source>
        <translation>O clock do DSP deve ser um número positivo de MHz, no máximo %1 MHz (recebido: %2).</translation>
    </message>
    <message>
        <source>Interrupt latency and automatic context save</source>
        <translation>Latência da interrupção e salvamento automático de contexto</translation>
    </message>
    <message>
        <source>Registers the ISR saves (CPU and FPU)</source>
        <translation>Registradores que a ISR salva (CPU e FPU)</translation>
    </message>
    <message>
        <source>Encoder read and speed scaling (per motor)</source>
        <translation>Leitura do encoder e escala da velocidade (por motor)</translation>
    </message>
    <message>
        <source>Float loads and stores (gains, reference, state)</source>
        <translation>Leituras e escritas de float (ganhos, referência, estado)</translation>
    </message>
    <message>
        <source>Float add and subtract</source>
        <translation>Soma e subtração em float</translation>
    </message>
    <message>
        <source>Float multiply</source>
        <translation>Multiplicação em float</translation>
    </message>
    <message>
        <source>Float divide (EINVF32 and two Newton-Raphson steps)</source>
        <translation>Divisão em float (EINVF32 e dois passos de Newton-Raphson)</translation>
    </message>
    <message>
        <source>Float compare, absolute value, negate, limit</source>
        <translation>Comparação, valor absoluto, negação e limite em float</translation>
    </message>
    <message>
        <source>Anti-windup branches</source>
        <translation>Desvios do anti-windup</translation>
    </message>
    <message>
        <source>Output scaling to the PWM compare value (per motor)</source>
        <translation>Escala da saída para o valor de comparação do PWM (por motor)</translation>
    </message>
    <message>
        <source>PWM compare and direction writes (per motor)</source>
        <translation>Escrita da comparação do PWM e da direção (por motor)</translation>
    </message>
    <message>
        <source>Interrupt flag clear and PIE acknowledge</source>
        <translation>Limpeza do flag da interrupção e reconhecimento no PIE</translation>
    </message>
    <message>
        <source>Registers the ISR restores</source>
        <translation>Registradores que a ISR restaura</translation>
    </message>
    <message>
        <source>Return from interrupt (IRET)</source>
        <translation>Retorno da interrupção (IRET)</translation>
    </message>
    <message>
        <source>The DSP's speed-loop interrupt takes up to %1 us (encoders %2 us, control laws %3 us) but the sampling period is %4 us: the interrupt would overrun and the wheels would not be controlled. Raise Ts to at least %5 us (to keep %6 % of the period for the sip-and-puff decoder and the serial link).</source>
        <translation>A interrupção das malhas de velocidade do DSP leva até %1 µs (encoders %2 µs, leis de controle %3 µs), mas o período de amostragem é %4 µs: a interrupção se sobreporia à seguinte e as rodas ficariam sem controle. Aumente Ts para pelo menos %5 µs (para manter %6 % do período para o decodificador sopro-e-sucção e a comunicação serial).</translation>
    </message>
    <message>
        <source>The DSP's speed-loop interrupt takes %1 us of the %2 us sampling period (up to %3 us): only %4 % is left for the sip-and-puff decoder and the serial link. Raise Ts to at least %5 us.</source>
        <translation>A interrupção das malhas de velocidade do DSP ocupa %1 µs dos %2 µs do período de amostragem (até %3 µs): só %4 % fica para o decodificador sopro-e-sucção e a comunicação serial. Aumente Ts para pelo menos %5 µs.</translation>
    </message>
    <message>
        <source>The braking test gave no stop.</source>
        <translation>O teste de frenagem não deu nenhuma parada.</translation>
    </message>
    <message>
        <source>The top speeds must be above 0 and at most 10 m/s.</source>
        <translation>As velocidades máximas devem ser maiores que 0 e no máximo 10 m/s.</translation>
    </message>
    <message>
        <source>The acceleration and deceleration must be above 0 and at most %1 m/s².</source>
        <translation>A aceleração e a desaceleração devem ser maiores que 0 e no máximo %1 m/s².</translation>
    </message>
    <message>
        <source>The braking-distance limit must be above 0 m.</source>
        <translation>O limite da distância de frenagem deve ser maior que 0 m.</translation>
    </message>
    <message>
        <source>The chair did not come to a standstill in the braking test: check the speed-loop gains.</source>
        <translation>A cadeira não chegou a parar no teste de frenagem: verifique os ganhos das malhas de velocidade.</translation>
    </message>
    <message>
        <source>The tremor damping must be between 0 and 100 %.</source>
        <translation>O amortecimento de tremor deve estar entre 0 e 100 %.</translation>
    </message>
    <message>
        <source>Every column of the recording must have one value per time.</source>
        <translation>Cada coluna da gravação deve ter um valor por instante.</translation>
    </message>
    <message>
        <source>The recording gives only one wheel speed; give both wl and wr, or v and w.</source>
        <translation>A gravação traz a velocidade de uma roda só; dê wl e wr, ou v e w.</translation>
    </message>
    <message>
        <source>The sensor's full scale must be a pressure above 0 hPa (default 20 hPa).</source>
        <translation>O fundo de escala do sensor deve ser uma pressão acima de 0 hPa (padrão 20 hPa).</translation>
    </message>
    <message>
        <source>The soft threshold (%1 hPa) must be above 0 hPa and below the sensor's full scale (%2 hPa).</source>
        <translation>O limiar suave (%1 hPa) deve estar acima de 0 hPa e abaixo do fundo de escala do sensor (%2 hPa).</translation>
    </message>
    <message>
        <source>The deadband (%1 hPa) must be at least 0 hPa and below the soft threshold (%2 hPa).</source>
        <translation>A zona morta (%1 hPa) deve ser pelo menos 0 hPa e abaixo do limiar suave (%2 hPa).</translation>
    </message>
    <message>
        <source>The %1 must be between %2 and %3 %4.</source>
        <translation>%1 deve estar entre %2 e %3 %4.</translation>
    </message>
    <message>
        <source>Standard</source>
        <translation>Padrão</translation>
    </message>
    <message>
        <source>A driving profile needs a name.</source>
        <translation>Um perfil de condução precisa de um nome.</translation>
    </message>
    <message>
        <source>The profile name "%1" is longer than %2 characters.</source>
        <translation>O nome de perfil "%1" tem mais de %2 caracteres.</translation>
    </message>
    <message>
        <source>Profile "%1": %2</source>
        <translation>Perfil "%1": %2</translation>
    </message>
    <message>
        <source>maximum forward speed</source>
        <translation>a velocidade máxima para frente</translation>
    </message>
    <message>
        <source>maximum reverse speed</source>
        <translation>a velocidade máxima em ré</translation>
    </message>
    <message>
        <source>maximum turn rate</source>
        <translation>a taxa máxima de giro</translation>
    </message>
    <message>
        <source>acceleration</source>
        <translation>a aceleração</translation>
    </message>
    <message>
        <source>deceleration</source>
        <translation>a desaceleração</translation>
    </message>
    <message>
        <source>turn acceleration</source>
        <translation>a aceleração de giro</translation>
    </message>
    <message>
        <source>tremor damping</source>
        <translation>o amortecimento de tremor</translation>
    </message>
    <message>
        <source>sensor's full scale</source>
        <translation>o fundo de escala do sensor</translation>
    </message>
    <message>
        <source>soft threshold</source>
        <translation>o limiar suave</translation>
    </message>
    <message>
        <source>the deadband must be at least 0 hPa, below the soft threshold (%1 hPa) and at most %2 hPa.</source>
        <translation>a zona morta deve ser de pelo menos 0 hPa, abaixo do limiar suave (%1 hPa) e de no máximo %2 hPa.</translation>
    </message>
    <message>
        <source>short window</source>
        <translation>a janela curta</translation>
    </message>
    <message>
        <source>medium window</source>
        <translation>a janela média</translation>
    </message>
    <message>
        <source>long window</source>
        <translation>a janela longa</translation>
    </message>
    <message>
        <source>window tolerance</source>
        <translation>a tolerância das janelas</translation>
    </message>
    <message>
        <source>minimum gap</source>
        <translation>o intervalo mínimo</translation>
    </message>
    <message>
        <source>the %1 must be a whole number of milliseconds between %2 and %3 s.</source>
        <translation>%1 deve ser um número inteiro de milissegundos entre %2 e %3 s.</translation>
    </message>
    <message>
        <source>the windows must be in the order short &lt; medium &lt; long.</source>
        <translation>as janelas devem estar na ordem curta &lt; média &lt; longa.</translation>
    </message>
    <message>
        <source>braking-distance limit</source>
        <translation>o limite da distância de frenagem</translation>
    </message>
    <message>
        <source>A chair holds 1 to %1 driving profiles; this one has %2.</source>
        <translation>Uma cadeira guarda de 1 a %1 perfis de condução; esta tem %2.</translation>
    </message>
    <message>
        <source>Two driving profiles are named "%1": each needs its own name.</source>
        <translation>Dois perfis de condução se chamam "%1": cada um precisa de um nome próprio.</translation>
    </message>
    <message>
        <source>Exactly one driving profile must be active.</source>
        <translation>Exatamente um perfil de condução deve estar ativo.</translation>
    </message>
    <message>
        <source>The attendant's profile must be one of the chair's profiles, or none.</source>
        <translation>O perfil do acompanhante deve ser um dos perfis da cadeira, ou nenhum.</translation>
    </message>
    <message>
        <source>The spreads of the motor gain K and the time constant T must be from 0 to less than 100 %.</source>
        <translation>As dispersões do ganho do motor K e da constante de tempo T devem ir de 0 a menos de 100 %.</translation>
    </message>
    <message>
        <source>The family must have between 1 and %1 motors (asked for %2).</source>
        <translation>A família deve ter entre 1 e %1 motores (pedidos: %2).</translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation>Cancelado.</translation>
    </message>
    <message>
        <source>puff</source>
        <translation>sopro</translation>
    </message>
    <message>
        <source>sip</source>
        <translation>sucção</translation>
    </message>
    <message>
        <source>A %1 of %2 s is shorter than the shortest window (%3 s): noise or a glitch.</source>
        <translation>Um pulso de %1 de %2 s é mais curto que a janela mais curta (%3 s): ruído ou falha.</translation>
    </message>
    <message>
        <source>A %1 of %2 s is longer than the longest window (%3 s).</source>
        <translation>Um pulso de %1 de %2 s é mais longo que a janela mais longa (%3 s).</translation>
    </message>
    <message>
        <source>A %1 of %2 s falls between two windows.</source>
        <translation>Um pulso de %1 de %2 s cai entre duas janelas.</translation>
    </message>
    <message>
        <source>A %1 still going when the recording ended at %2 s.</source>
        <translation>Um pulso de %1 ainda em curso quando a gravação terminou, em %2 s.</translation>
    </message>
    <message>
        <source>the hard threshold must be 0 hPa (none) or above the soft threshold (%1 hPa) and below the sensor's full scale (%2 hPa), which a saturated sensor reads and never passes.</source>
        <translation>o limiar forte deve ser 0 hPa (nenhum) ou acima do limiar suave (%1 hPa) e abaixo do fundo de escala do sensor (%2 hPa), que um sensor saturado lê e nunca ultrapassa.</translation>
    </message>
    <message>
        <source>The hard threshold must be above the threshold and below the full scale (1), which a saturated sensor reads and never passes, or 0 for none.</source>
        <translation>O limiar forte deve estar acima do limiar e abaixo do fundo de escala (1), que um sensor saturado lê e nunca ultrapassa, ou 0 para nenhum.</translation>
    </message>
    <message>
        <source>The hard threshold (%1 hPa) must be above the soft threshold (%2 hPa) and below the sensor's full scale (%3 hPa), which a saturated sensor reads and never passes, or 0 for none.</source>
        <translation>O limiar forte (%1 hPa) deve estar acima do limiar suave (%2 hPa) e abaixo do fundo de escala do sensor (%3 hPa), que um sensor saturado lê e nunca ultrapassa, ou 0 para nenhum.</translation>
    </message>
</context>
<context>
    <name>rehab::wheelchair::BrakingCheckResult</name>
    <message>
        <source>The chair needs %1 m to stop from its top forward speed of %2 m/s, more than the %3 m allowed. Push this profile anyway?</source>
        <translation>A cadeira precisa de %1 m para parar a partir da velocidade máxima para frente de %2 m/s, mais que os %3 m permitidos. Enviar este perfil mesmo assim?</translation>
    </message>
    <message>
        <source>The chair needs %1 m to stop from its top reverse speed of %2 m/s, more than the %3 m allowed. Push this profile anyway?</source>
        <translation>A cadeira precisa de %1 m para parar a partir da velocidade máxima em marcha à ré de %2 m/s, mais que os %3 m permitidos. Enviar este perfil mesmo assim?</translation>
    </message>
</context>
<context>
    <name>rehab::widgets</name>
    <message>
        <source>The stimulator output would jump from one extreme to the other.</source>
        <translation>A saída do estimulador saltaria de um extremo ao outro.</translation>
    </message>
    <message>
        <source>The loop is unstable: the force would grow out of control.</source>
        <translation>A malha é instável: a força cresceria sem controle.</translation>
    </message>
    <message>
        <source>These gains cannot be sent to the stimulator: one of them is negative.</source>
        <translation>Estes ganhos não podem ser enviados ao estimulador: um deles é negativo.</translation>
    </message>
    <message>
        <source>The microcontroller cannot sample at exactly the requested period.</source>
        <translation>O microcontrolador não consegue amostrar exatamente no período pedido.</translation>
    </message>
    <message>
        <source>The microcontroller's timer cannot produce this sampling period.</source>
        <translation>O timer do microcontrolador não consegue produzir este período de amostragem.</translation>
    </message>
    <message>
        <source>The stimulator output reaches its limit: the response is slower than designed.</source>
        <translation>A saída do estimulador atinge o limite: a resposta fica mais lenta que o projetado.</translation>
    </message>
    <message>
        <source>The force signal goes beyond what the sensor input can measure.</source>
        <translation>O sinal de força vai além do que a entrada do sensor consegue medir.</translation>
    </message>
    <message>
        <source>The converter is too coarse for the precision asked for.</source>
        <translation>O conversor é grosseiro demais para a precisão pedida.</translation>
    </message>
    <message>
        <source>A gain is too small for the microcontroller's number format.</source>
        <translation>Um ganho é pequeno demais para o formato numérico do microcontrolador.</translation>
    </message>
    <message>
        <source>The force has not settled by the end of the simulation.</source>
        <translation>A força não se estabeleceu até o fim da simulação.</translation>
    </message>
    <message>
        <source>Note</source>
        <translation>Observação</translation>
    </message>
    <message>
        <source>Digital, z-plane pole-zero cancellation</source>
        <translation>Digital, cancelamento polo-zero no plano z</translation>
    </message>
    <message>
        <source>Analog pole placement (Astrom &amp; Hagglund)</source>
        <translation>Alocação de polos analógica (Åström &amp; Hägglund)</translation>
    </message>
    <message>
        <source>on the error</source>
        <translation>sobre o erro</translation>
    </message>
    <message>
        <source>on the measurement (as the firmware)</source>
        <translation>sobre a medição (como o firmware)</translation>
    </message>
    <message>
        <source>double precision (64 bits)</source>
        <translation>precisão dupla (64 bits)</translation>
    </message>
    <message>
        <source>single precision (32-bit float, as the PIC)</source>
        <translation>precisão simples (float de 32 bits, como o PIC)</translation>
    </message>
    <message>
        <source>wraps around (as the firmware)</source>
        <translation>dá a volta (como o firmware)</translation>
    </message>
    <message>
        <source>held at the limit</source>
        <translation>mantido no limite</translation>
    </message>
    <message>
        <source>negative (%1): cannot be sent</source>
        <translation>negativo (%1): não pode ser enviado</translation>
    </message>
    <message>
        <source>not representable</source>
        <translation>não representável</translation>
    </message>
    <message>
        <source>Final value y_f: the last sample of the simulated response.</source>
        <translation>Valor final y_f: a última amostra da resposta simulada.</translation>
    </message>
    <message>
        <source>Rise time: from the first crossing of %1 % to the first crossing of %2 % of the way from the start to y_f, interpolated between samples.</source>
        <translation>Tempo de subida: da primeira passagem por %1 % à primeira passagem por %2 % do caminho entre o início e y_f, interpolado entre amostras.</translation>
    </message>
    <message>
        <source>Overshoot: (peak − y_f) / (y_f − start) × 100 %, and 0 when the peak does not exceed y_f.</source>
        <translation>Sobressinal: (pico − y_f) / (y_f − início) × 100 %, e 0 quando o pico não passa de y_f.</translation>
    </message>
    <message>
        <source>Steady-state error: setpoint − y_f.</source>
        <translation>Erro em regime permanente: referência − y_f.</translation>
    </message>
    <message>
        <source>Patient</source>
        <translation>Paciente</translation>
    </message>
    <message>
        <source>z-plane</source>
        <translation>plano z</translation>
    </message>
    <message>
        <source>analog</source>
        <translation>analógico</translation>
    </message>
    <message>
        <source>%1 · %2, te = %3 s</source>
        <translation>%1 · %2, te = %3 s</translation>
    </message>
    <message>
        <source>Time [s]</source>
        <translation>Tempo [s]</translation>
    </message>
    <message>
        <source>Force signal y [V]</source>
        <translation>Sinal de força y [V]</translation>
    </message>
    <message>
        <source>Settling band ±%1 %</source>
        <translation>Faixa de estabelecimento ±%1 %</translation>
    </message>
    <message>
        <source>Setpoint</source>
        <translation>Referência</translation>
    </message>
    <message>
        <source>Rise time %1 s</source>
        <translation>Tempo de subida %1 s</translation>
    </message>
    <message>
        <source>Settling time %1 s</source>
        <translation>Tempo de estabelecimento %1 s</translation>
    </message>
    <message>
        <source>Peak %1 V (%2 % overshoot)</source>
        <translation>Pico %1 V (sobressinal de %2 %)</translation>
    </message>
    <message>
        <source>Controller output u [V]</source>
        <translation>Saída do controlador u [V]</translation>
    </message>
    <message>
        <source>D/A range %1 .. %2 V</source>
        <translation>Faixa do D/A %1 .. %2 V</translation>
    </message>
    <message>
        <source>D/A lower limit</source>
        <translation>Limite inferior do D/A</translation>
    </message>
    <message>
        <source>u(t): PID output</source>
        <translation>u(t): saída do PID</translation>
    </message>
    <message>
        <source>Page %1</source>
        <translation>Página %1</translation>
    </message>
    <message>
        <source>not simulated (ideal)</source>
        <translation>não simulado (ideal)</translation>
    </message>
    <message>
        <source>%1 bits over %2 .. %3 V, code offset %4, out of range: %5</source>
        <translation>%1 bits em %2 .. %3 V, deslocamento de código %4, fora da faixa: %5</translation>
    </message>
    <message>
        <source>Cannot write the report to %1: %2. Choose another folder.</source>
        <translation>Não foi possível gravar o relatório em %1: %2. Escolha outra pasta.</translation>
    </message>
    <message>
        <source>(no name)</source>
        <translation>(sem nome)</translation>
    </message>
    <message>
        <source>EENM-PID report: %1</source>
        <translation>Relatório EENM-PID: %1</translation>
    </message>
    <message>
        <source>Cannot start the PDF for %1.</source>
        <translation>Não foi possível iniciar o PDF para %1.</translation>
    </message>
    <message>
        <source>EENM-PID report</source>
        <translation>Relatório EENM-PID</translation>
    </message>
    <message>
        <source>Digital PID for neuromuscular electrical stimulation · %1 · Rehab Control Workbench %2</source>
        <translation>PID digital para estimulação elétrica neuromuscular · %1 · Rehab Control Workbench %2</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Nome</translation>
    </message>
    <message>
        <source>ID</source>
        <translation>ID</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>(nenhum)</translation>
    </message>
    <message>
        <source>Static gain β</source>
        <translation>Ganho estático β</translation>
    </message>
    <message>
        <source>%1 N·s</source>
        <translation>%1 N·s</translation>
    </message>
    <message>
        <source>Damping ξ</source>
        <translation>Amortecimento ξ</translation>
    </message>
    <message>
        <source>Natural frequency ωn</source>
        <translation>Frequência natural ωn</translation>
    </message>
    <message>
        <source>%1 rad/s</source>
        <translation>%1 rad/s</translation>
    </message>
    <message>
        <source>Muscle model G(s)</source>
        <translation>Modelo muscular G(s)</translation>
    </message>
    <message>
        <source>β ωn² / (s² + 2 ξ ωn s + ωn²) = %1 / (s² + %2 s + %3)</source>
        <translation>β ωn² / (s² + 2 ξ ωn s + ωn²) = %1 / (s² + %2 s + %3)</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>Observações</translation>
    </message>
    <message>
        <source>Specifications and method</source>
        <translation>Especificações e método</translation>
    </message>
    <message>
        <source>Microcontroller clock</source>
        <translation>Frequência do microcontrolador</translation>
    </message>
    <message>
        <source>%1 MHz</source>
        <translation>%1 MHz</translation>
    </message>
    <message>
        <source>Sampling time Ts</source>
        <translation>Tempo de amostragem Ts</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>Desired settling time</source>
        <translation>Tempo de estabelecimento desejado</translation>
    </message>
    <message>
        <source>Design method</source>
        <translation>Método de projeto</translation>
    </message>
    <message>
        <source>Method parameters</source>
        <translation>Parâmetros do método</translation>
    </message>
    <message>
        <source>ψ = %1</source>
        <translation>ψ = %1</translation>
    </message>
    <message>
        <source>overshoot %1 %, α = %2</source>
        <translation>sobressinal %1 %, α = %2</translation>
    </message>
    <message>
        <source>Precision for sizing</source>
        <translation>Precisão para o dimensionamento</translation>
    </message>
    <message>
        <source>%1 % of the setpoint</source>
        <translation>%1 % da referência</translation>
    </message>
    <message>
        <source>Simulation</source>
        <translation>Simulação</translation>
    </message>
    <message>
        <source>%1 s, step of %2 V</source>
        <translation>%1 s, degrau de %2 V</translation>
    </message>
    <message>
        <source>Derivative</source>
        <translation>Derivada</translation>
    </message>
    <message>
        <source>Arithmetic</source>
        <translation>Aritmética</translation>
    </message>
    <message>
        <source>A/D converter</source>
        <translation>Conversor A/D</translation>
    </message>
    <message>
        <source>D/A converter</source>
        <translation>Conversor D/A</translation>
    </message>
    <message>
        <source>Gains as the firmware reads them</source>
        <translation>Ganhos como o firmware os lê</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>sim</translation>
    </message>
    <message>
        <source>no</source>
        <translation>não</translation>
    </message>
    <message>
        <source>Sampling at the timer's real period</source>
        <translation>Amostragem no período real do timer</translation>
    </message>
    <message>
        <source>Settling band</source>
        <translation>Faixa de estabelecimento</translation>
    </message>
    <message>
        <source>±%1 %</source>
        <translation>±%1 %</translation>
    </message>
    <message>
        <source>PID gains</source>
        <translation>Ganhos do PID</translation>
    </message>
    <message>
        <source>Kp</source>
        <translation>Kp</translation>
    </message>
    <message>
        <source>Ki</source>
        <translation>Ki</translation>
    </message>
    <message>
        <source>Kd</source>
        <translation>Kd</translation>
    </message>
    <message>
        <source>Ti = Kp/Ki</source>
        <translation>Ti = Kp/Ki</translation>
    </message>
    <message>
        <source>Td = Kd/Kp</source>
        <translation>Td = Kd/Kp</translation>
    </message>
    <message>
        <source>Ts</source>
        <translation>Ts</translation>
    </message>
    <message>
        <source>No design: %1</source>
        <translation>Sem projeto: %1</translation>
    </message>
    <message>
        <source>Simulated step response</source>
        <translation>Resposta ao degrau simulada</translation>
    </message>
    <message>
        <source>Rise time (%1-%2 %)</source>
        <translation>Tempo de subida (%1-%2 %)</translation>
    </message>
    <message>
        <source>s</source>
        <translation>s</translation>
    </message>
    <message>
        <source>Settling time (±%1 %)</source>
        <translation>Tempo de estabelecimento (±%1 %)</translation>
    </message>
    <message>
        <source>not settled</source>
        <translation>não estabelecido</translation>
    </message>
    <message>
        <source>Overshoot</source>
        <translation>Sobressinal</translation>
    </message>
    <message>
        <source>%</source>
        <translation>%</translation>
    </message>
    <message>
        <source>Peak</source>
        <translation>Pico</translation>
    </message>
    <message>
        <source>%1 at %2</source>
        <translation>%1 em %2</translation>
    </message>
    <message>
        <source>V</source>
        <translation>V</translation>
    </message>
    <message>
        <source>Final value</source>
        <translation>Valor final</translation>
    </message>
    <message>
        <source>Steady-state error</source>
        <translation>Erro em regime permanente</translation>
    </message>
    <message>
        <source>Force signal range</source>
        <translation>Faixa do sinal de força</translation>
    </message>
    <message>
        <source>%1 to %2 V</source>
        <translation>%1 a %2 V</translation>
    </message>
    <message>
        <source>Controller output range</source>
        <translation>Faixa da saída do controlador</translation>
    </message>
    <message>
        <source>Definitions</source>
        <translation>Definições</translation>
    </message>
    <message>
        <source>Digital implementation</source>
        <translation>Implementação digital</translation>
    </message>
    <message>
        <source>A/D bits needed</source>
        <translation>Bits necessários no A/D</translation>
    </message>
    <message>
        <source>D/A bits needed</source>
        <translation>Bits necessários no D/A</translation>
    </message>
    <message>
        <source>Word length</source>
        <translation>Comprimento de palavra</translation>
    </message>
    <message>
        <source>%1 bits: the smallest value %2 = %3 = 2^%4 needs %5 mantissa bits plus a sign bit</source>
        <translation>%1 bits: o menor valor %2 = %3 = 2^%4 precisa de %5 bits de mantissa mais um bit de sinal</translation>
    </message>
    <message>
        <source>Fits 32-bit float</source>
        <translation>Cabe em float de 32 bits</translation>
    </message>
    <message>
        <source>Timer 0 increments N</source>
        <translation>Incrementos N do Timer 0</translation>
    </message>
    <message>
        <source>Prescaler / T0CON code</source>
        <translation>Prescaler / código T0CON</translation>
    </message>
    <message>
        <source>1:%1 / %2 (T0CON = 0x80 + code)</source>
        <translation>1:%1 / %2 (T0CON = 0x80 + código)</translation>
    </message>
    <message>
        <source>Real sampling period</source>
        <translation>Período de amostragem real</translation>
    </message>
    <message>
        <source>Timer 0</source>
        <translation>Timer 0</translation>
    </message>
    <message>
        <source>Warnings</source>
        <translation>Avisos</translation>
    </message>
    <message>
        <source>No warnings: the design can be sent to the stimulator.</source>
        <translation>Nenhum aviso: o projeto pode ser enviado ao estimulador.</translation>
    </message>
    <message>
        <source>Plots</source>
        <translation>Gráficos</translation>
    </message>
    <message>
        <source>Figure 1. Force signal y(t) of the simulated digital loop, with the setpoint, the settling band and the rise-time, settling-time and peak markers.</source>
        <translation>Figura 1. Sinal de força y(t) da malha digital simulada, com a referência, a faixa de estabelecimento e os marcadores de tempo de subida, tempo de estabelecimento e pico.</translation>
    </message>
    <message>
        <source>Figure 2. Controller output u(t) with the D/A converter's range.</source>
        <translation>Figura 2. Saída do controlador u(t) com a faixa do conversor D/A.</translation>
    </message>
    <message>
        <source>Configuration</source>
        <translation>Configuração</translation>
    </message>
    <message>
        <source>Software version</source>
        <translation>Versão do software</translation>
    </message>
    <message>
        <source>Report date</source>
        <translation>Data do relatório</translation>
    </message>
    <message>
        <source>SHA-256 of the configuration</source>
        <translation>SHA-256 da configuração</translation>
    </message>
    <message>
        <source>The SHA-256 identifies every input of this study (patient, specifications, method and simulation options); the same configuration always gives the same digest.</source>
        <translation>O SHA-256 identifica todas as entradas deste estudo (paciente, especificações, método e opções de simulação); a mesma configuração sempre gera o mesmo resumo.</translation>
    </message>
    <message>
        <source>Could not finish the PDF for %1.</source>
        <translation>Não foi possível concluir o PDF para %1.</translation>
    </message>
    <message>
        <source>Nominal patient</source>
        <translation>Paciente nominal</translation>
    </message>
    <message>
        <source>Worst: %1</source>
        <translation>Pior: %1</translation>
    </message>
    <message>
        <source>β ±%1 %, ξ ±%2 %, ωn ±%3 %</source>
        <translation>β ±%1 %, ξ ±%2 %, ωn ±%3 %</translation>
    </message>
    <message>
        <source>grid of %1 points per parameter, %2 patients</source>
        <translation>grade de %1 pontos por parâmetro, %2 pacientes</translation>
    </message>
    <message>
        <source>Monte Carlo, %1 patients, seed %2</source>
        <translation>Monte Carlo, %1 pacientes, semente %2</translation>
    </message>
    <message>
        <source>%1 · %2</source>
        <translation>%1 · %2</translation>
    </message>
    <message>
        <source>(no finite value)</source>
        <translation>(nenhum valor finito)</translation>
    </message>
    <message>
        <source>min %1 · p5 %2 · median %3 · p95 %4 · max %5</source>
        <translation>mín %1 · p5 %2 · mediana %3 · p95 %4 · máx %5</translation>
    </message>
    <message>
        <source>Envelope of %1 patients (min .. max)</source>
        <translation>Envoltória de %1 pacientes (mín .. máx)</translation>
    </message>
    <message>
        <source>Settling time [s]</source>
        <translation>Tempo de estabelecimento [s]</translation>
    </message>
    <message>
        <source>Overshoot [%]</source>
        <translation>Sobressinal [%]</translation>
    </message>
    <message>
        <source>Meets the specification (%1)</source>
        <translation>Atende à especificação (%1)</translation>
    </message>
    <message>
        <source>Does not meet it (%1)</source>
        <translation>Não atende (%1)</translation>
    </message>
    <message>
        <source>Overshoot limit %1 %</source>
        <translation>Limite de sobressinal %1 %</translation>
    </message>
    <message>
        <source>Setpoint r(t)</source>
        <translation>Referência r(t)</translation>
    </message>
    <message>
        <source>Force y(t)</source>
        <translation>Força y(t)</translation>
    </message>
    <message>
        <source>Worst error %1 at %2 s</source>
        <translation>Pior erro %1 em %2 s</translation>
    </message>
    <message>
        <source>Stimulus u [V]</source>
        <translation>Estímulo u [V]</translation>
    </message>
    <message>
        <source>Output limit %1 V</source>
        <translation>Limite de saída %1 V</translation>
    </message>
    <message>
        <source>D/A upper limit %1 V</source>
        <translation>Limite superior do D/A %1 V</translation>
    </message>
    <message>
        <source>Stimulus applied</source>
        <translation>Estímulo aplicado</translation>
    </message>
    <message>
        <source>Limit reached at %1 s</source>
        <translation>Limite atingido em %1 s</translation>
    </message>
    <message>
        <source>β / β at start</source>
        <translation>β / β no início</translation>
    </message>
    <message>
        <source>Muscle gain fraction</source>
        <translation>Fração do ganho muscular</translation>
    </message>
    <message>
        <source>Final fraction %1</source>
        <translation>Fração final %1</translation>
    </message>
    <message>
        <source>Cannot read the setpoint step "%1": write time:value, e.g. 30:0.8, 60:0.5 (seconds and volts).</source>
        <translation>Não foi possível ler o degrau de referência "%1": escreva tempo:valor, por exemplo 30:0.8, 60:0.5 (segundos e volts).</translation>
    </message>
    <message>
        <source>none, as the firmware: the limit acts after the D/A and the integral winds up</source>
        <translation>nenhum, como o firmware: o limite atua depois do D/A e a integral acumula (windup)</translation>
    </message>
    <message>
        <source>conditional integration</source>
        <translation>integração condicional</translation>
    </message>
    <message>
        <source>back-calculation</source>
        <translation>retrocálculo (back-calculation)</translation>
    </message>
    <message>
        <source>none</source>
        <translation>nenhum</translation>
    </message>
    <message>
        <source>Clinical output limit</source>
        <translation>Limite clínico de saída</translation>
    </message>
    <message>
        <source>%1 V</source>
        <translation>%1 V</translation>
    </message>
    <message>
        <source>none (the D/A range)</source>
        <translation>nenhum (a faixa do D/A)</translation>
    </message>
    <message>
        <source>Anti-windup</source>
        <translation>Anti-windup</translation>
    </message>
    <message>
        <source>Robustness</source>
        <translation>Robustez</translation>
    </message>
    <message>
        <source>The design above, kept fixed, simulated on a family of patients around this one: how it behaves on the patient you will really have.</source>
        <translation>O projeto acima, mantido fixo, simulado em uma família de pacientes em torno deste: como ele se comporta no paciente que você terá de fato.</translation>
    </message>
    <message>
        <source>Family</source>
        <translation>Família</translation>
    </message>
    <message>
        <source>Ranges</source>
        <translation>Faixas</translation>
    </message>
    <message>
        <source>β %1 .. %2 N·s, ξ %3 .. %4, ωn %5 .. %6 rad/s</source>
        <translation>β %1 .. %2 N·s, ξ %3 .. %4, ωn %5 .. %6 rad/s</translation>
    </message>
    <message>
        <source>Share meeting the specification</source>
        <translation>Parcela que atende à especificação</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <source>Unstable or never settling</source>
        <translation>Instáveis ou que nunca se estabelecem</translation>
    </message>
    <message>
        <source>D/A wrap-around</source>
        <translation>Estouro circular do D/A</translation>
    </message>
    <message>
        <source>Peak output [V]</source>
        <translation>Saída de pico [V]</translation>
    </message>
    <message>
        <source>Worst patient</source>
        <translation>Pior paciente</translation>
    </message>
    <message>
        <source>Figure 3. Envelope (min .. max) of the force y(t) over the family, with the nominal patient, the worst patient and a few others.</source>
        <translation>Figura 3. Envoltória (mín .. máx) da força y(t) sobre a família, com o paciente nominal, o pior paciente e alguns outros.</translation>
    </message>
    <message>
        <source>Fatigue</source>
        <translation>Fadiga</translation>
    </message>
    <message>
        <source>Profile</source>
        <translation>Perfil</translation>
    </message>
    <message>
        <source>linear</source>
        <translation>linear</translation>
    </message>
    <message>
        <source>exponential</source>
        <translation>exponencial</translation>
    </message>
    <message>
        <source>β falls to</source>
        <translation>β cai para</translation>
    </message>
    <message>
        <source>%1 % over %2 s</source>
        <translation>%1 % em %2 s</translation>
    </message>
    <message>
        <source>Session</source>
        <translation>Sessão</translation>
    </message>
    <message>
        <source>Worst tracking error</source>
        <translation>Pior erro de seguimento</translation>
    </message>
    <message>
        <source>Figure 4. Force and setpoint while the muscle tires.</source>
        <translation>Figura 4. Força e referência enquanto o músculo fadiga.</translation>
    </message>
    <message>
        <source>Left speed loop</source>
        <translation>Malha de velocidade esquerda</translation>
    </message>
    <message>
        <source>Right speed loop</source>
        <translation>Malha de velocidade direita</translation>
    </message>
    <message>
        <source>Left motor</source>
        <translation>Motor esquerdo</translation>
    </message>
    <message>
        <source>Right motor</source>
        <translation>Motor direito</translation>
    </message>
    <message>
        <source>P (proportional)</source>
        <translation>P (proporcional)</translation>
    </message>
    <message>
        <source>PI (proportional-integral)</source>
        <translation>PI (proporcional-integral)</translation>
    </message>
    <message>
        <source>PID (proportional-integral-derivative)</source>
        <translation>PID (proporcional-integral-derivativo)</translation>
    </message>
    <message>
        <source>stop</source>
        <translation>parar</translation>
    </message>
    <message>
        <source>forward</source>
        <translation>frente</translation>
    </message>
    <message>
        <source>backward</source>
        <translation>ré</translation>
    </message>
    <message>
        <source>left</source>
        <translation>esquerda</translation>
    </message>
    <message>
        <source>right</source>
        <translation>direita</translation>
    </message>
    <message>
        <source>none: no Kp makes this loop stable</source>
        <translation>nenhum: nenhum Kp torna esta malha estável</translation>
    </message>
    <message>
        <source>every Kp</source>
        <translation>todo Kp</translation>
    </message>
    <message>
        <source> or </source>
        <translation> ou </translation>
    </message>
    <message>
        <source>fraction of full scale</source>
        <translation>fração do fundo de escala</translation>
    </message>
    <message>
        <source>Kp [V/(rad/s)]</source>
        <translation>Kp [V/(rad/s)]</translation>
    </message>
    <message>
        <source>Ki [V/rad]</source>
        <translation>Ki [V/rad]</translation>
    </message>
    <message>
        <source>The whole digital region</source>
        <translation>Toda a região digital</translation>
    </message>
    <message>
        <source>Around the current gains</source>
        <translation>Em torno dos ganhos atuais</translation>
    </message>
    <message>
        <source>continuous loop stable</source>
        <translation>malha contínua estável</translation>
    </message>
    <message>
        <source>digital loop stable at Ts = %1 ms</source>
        <translation>malha digital estável com Ts = %1 ms</translation>
    </message>
    <message>
        <source>current gains (dashed: their Ki)</source>
        <translation>ganhos atuais (tracejado: o seu Ki)</translation>
    </message>
    <message>
        <source>Peak %1 %2 (%3 % overshoot)</source>
        <translation>Pico %1 %2 (sobressinal de %3 %)</translation>
    </message>
    <message>
        <source>not settled within %1 s</source>
        <translation>não acomodou em %1 s</translation>
    </message>
    <message>
        <source>Figure %1. %2</source>
        <translation>Figura %1. %2</translation>
    </message>
    <message>
        <source>The chair</source>
        <translation>A cadeira</translation>
    </message>
    <message>
        <source>Quantity</source>
        <translation>Grandeza</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Valor</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>Unidade</translation>
    </message>
    <message>
        <source>Drive wheel radius R</source>
        <translation>Raio da roda motriz R</translation>
    </message>
    <message>
        <source>m</source>
        <translation>m</translation>
    </message>
    <message>
        <source>Distance between the drive wheels D</source>
        <translation>Distância entre as rodas motrizes D</translation>
    </message>
    <message>
        <source>Gear ratio m (motor turns per wheel turn)</source>
        <translation>Relação de redução m (voltas do motor por volta da roda)</translation>
    </message>
    <message>
        <source>PWM limit (largest armature voltage, ±)</source>
        <translation>Limite do PWM (maior tensão de armadura, ±)</translation>
    </message>
    <message>
        <source>Maximum linear speed V</source>
        <translation>Velocidade linear máxima V</translation>
    </message>
    <message>
        <source>m/s</source>
        <translation>m/s</translation>
    </message>
    <message>
        <source>Maximum angular speed W</source>
        <translation>Velocidade angular máxima W</translation>
    </message>
    <message>
        <source>rad/s</source>
        <translation>rad/s</translation>
    </message>
    <message>
        <source>Acceleration ramp on the V reference</source>
        <translation>Rampa de aceleração na referência de V</translation>
    </message>
    <message>
        <source>m/s²</source>
        <translation>m/s²</translation>
    </message>
    <message>
        <source>Acceleration ramp on the W reference</source>
        <translation>Rampa de aceleração na referência de W</translation>
    </message>
    <message>
        <source>rad/s²</source>
        <translation>rad/s²</translation>
    </message>
    <message>
        <source>Command speeds: what each decoded command asks for.</source>
        <translation>Velocidades dos comandos: o que cada comando decodificado pede.</translation>
    </message>
    <message>
        <source>Cruise speed (after “forward”)</source>
        <translation>Velocidade de cruzeiro (após “frente”)</translation>
    </message>
    <message>
        <source>Reverse speed (after “backward”)</source>
        <translation>Velocidade de ré (após “ré”)</translation>
    </message>
    <message>
        <source>Turn rate (after “left” or “right”)</source>
        <translation>Taxa de giro (após “esquerda” ou “direita”)</translation>
    </message>
    <message>
        <source>Turning keeps the linear speed</source>
        <translation>O giro mantém a velocidade linear</translation>
    </message>
    <message>
        <source>no (turns on the spot)</source>
        <translation>não (gira no lugar)</translation>
    </message>
    <message>
        <source>Cruise speed at the motor shaft (the speed-loop step below)</source>
        <translation>Velocidade de cruzeiro no eixo do motor (o degrau das malhas de velocidade abaixo)</translation>
    </message>
    <message>
        <source>Motor models</source>
        <translation>Modelos dos motores</translation>
    </message>
    <message>
        <source>H(s) = ω(s) / V(s) = K m / (T s + 1) = b / (s + p), with b = K m / T and p = 1 / T: armature voltage [V] to the motor-shaft speed the encoder measures [rad/s].</source>
        <translation>H(s) = ω(s) / V(s) = K m / (T s + 1) = b / (s + p), com b = K m / T e p = 1 / T: da tensão de armadura [V] à velocidade do eixo do motor que o encoder mede [rad/s].</translation>
    </message>
    <message>
        <source>Gain K m [rad/s per V]</source>
        <translation>Ganho K m [rad/s por V]</translation>
    </message>
    <message>
        <source>Time constant T [s]</source>
        <translation>Constante de tempo T [s]</translation>
    </message>
    <message>
        <source>Pole form b / (s + p)</source>
        <translation>Forma de polo b / (s + p)</translation>
    </message>
    <message>
        <source>The paper's identified model (reference)</source>
        <translation>Modelo identificado no artigo (referência)</translation>
    </message>
    <message>
        <source>The paper's K m [rad/s per V], T [s]</source>
        <translation>K m [rad/s por V] e T [s] do artigo</translation>
    </message>
    <message>
        <source>The paper identified its motors from a 7 V step sampled at 1 ms, filtered at 50 Hz, with an ARMAX fit.</source>
        <translation>O artigo identificou os motores a partir de um degrau de 7 V amostrado a 1 ms, filtrado em 50 Hz, com ajuste ARMAX.</translation>
    </message>
    <message>
        <source>Controller</source>
        <translation>Controlador</translation>
    </message>
    <message>
        <source>V/(rad/s)</source>
        <translation>V/(rad/s)</translation>
    </message>
    <message>
        <source>V/rad</source>
        <translation>V/rad</translation>
    </message>
    <message>
        <source>Kd (on the measurement)</source>
        <translation>Kd (sobre a medição)</translation>
    </message>
    <message>
        <source>V·s/rad</source>
        <translation>V·s/rad</translation>
    </message>
    <message>
        <source>Sampling period Ts</source>
        <translation>Período de amostragem Ts</translation>
    </message>
    <message>
        <source>%1 ms</source>
        <translation>%1 ms</translation>
    </message>
    <message>
        <source>The stable Kp sets are exact (Routh on the characteristic polynomial; the digital loop through w = (z − 1)/(z + 1) with the motor discretized by ZOH) at this loop's Ki and Kd.</source>
        <translation>Os conjuntos de Kp estável são exatos (Routh sobre o polinômio característico; a malha digital por w = (z − 1)/(z + 1) com o motor discretizado por ZOH) com o Ki e o Kd desta malha.</translation>
    </message>
    <message>
        <source>The digital loop is stable.</source>
        <translation>A malha digital é estável.</translation>
    </message>
    <message>
        <source>The digital loop is UNSTABLE with Kp = %1: choose Kp within the digital set above.</source>
        <translation>A malha digital é INSTÁVEL com Kp = %1: escolha Kp dentro do conjunto digital acima.</translation>
    </message>
    <message>
        <source>The (Kp, Ki) stability region is drawn for PI and PID loops; this loop is P, its stable Kp set is given above.</source>
        <translation>A região de estabilidade (Kp, Ki) é desenhada para malhas PI e PID; esta malha é P, e o seu conjunto de Kp estável está acima.</translation>
    </message>
    <message>
        <source>No stability region: %1</source>
        <translation>Sem região de estabilidade: %1</translation>
    </message>
    <message>
        <source>%1: stability regions in the (Kp, Ki) plane at Kd = %2 of the continuous loop and of the digital loop at Ts = %3 ms, on the left the whole digital region, on the right around the current gains; each drawn from the exact Kp sets of its Ki rows.</source>
        <translation>%1: regiões de estabilidade no plano (Kp, Ki) com Kd = %2 da malha contínua e da malha digital com Ts = %3 ms, à esquerda toda a região digital, à direita em torno dos ganhos atuais; cada uma desenhada a partir dos conjuntos exatos de Kp das suas linhas de Ki.</translation>
    </message>
    <message>
        <source>Left motor step response</source>
        <translation>Resposta ao degrau do motor esquerdo</translation>
    </message>
    <message>
        <source>Right motor step response</source>
        <translation>Resposta ao degrau do motor direito</translation>
    </message>
    <message>
        <source>Speed reference step of %1 rad/s at the motor shaft (the cruise speed) from rest, PWM limit ±%2 V, simulated sample by sample at Ts.</source>
        <translation>Degrau de referência de velocidade de %1 rad/s no eixo do motor (a velocidade de cruzeiro) a partir do repouso, limite do PWM ±%2 V, simulado amostra a amostra com Ts.</translation>
    </message>
    <message>
        <source>Shaft speed ω [rad/s]</source>
        <translation>Velocidade do eixo ω [rad/s]</translation>
    </message>
    <message>
        <source>Reference %1 rad/s</source>
        <translation>Referência %1 rad/s</translation>
    </message>
    <message>
        <source>ω(t): %1</source>
        <translation>ω(t): %1</translation>
    </message>
    <message>
        <source>Voltage [V]</source>
        <translation>Tensão [V]</translation>
    </message>
    <message>
        <source>PWM limit ±%1 V</source>
        <translation>Limite do PWM ±%1 V</translation>
    </message>
    <message>
        <source>PWM lower limit</source>
        <translation>Limite inferior do PWM</translation>
    </message>
    <message>
        <source>v(t): speed-loop output</source>
        <translation>v(t): saída da malha de velocidade</translation>
    </message>
    <message>
        <source>%1: shaft speed after the step, with the reference, the settling band and the rise-time, settling-time and peak markers.</source>
        <translation>%1: velocidade do eixo após o degrau, com a referência, a faixa de estabelecimento e as marcas de tempo de subida, tempo de estabelecimento e pico.</translation>
    </message>
    <message>
        <source>%1: armature voltage the speed loop applies, with the PWM limits.</source>
        <translation>%1: tensão de armadura que a malha de velocidade aplica, com os limites do PWM.</translation>
    </message>
    <message>
        <source>Armature voltage range</source>
        <translation>Faixa da tensão de armadura</translation>
    </message>
    <message>
        <source>Time at the PWM limit</source>
        <translation>Tempo no limite do PWM</translation>
    </message>
    <message>
        <source>The response grows without bound: these gains make the loop unstable.</source>
        <translation>A resposta cresce sem limite: estes ganhos tornam a malha instável.</translation>
    </message>
    <message>
        <source>Angular response to “%1”</source>
        <translation>Resposta angular a “%1”</translation>
    </message>
    <message>
        <source>Linear response to “%1”</source>
        <translation>Resposta linear a “%1”</translation>
    </message>
    <message>
        <source>Target W</source>
        <translation>W pedido</translation>
    </message>
    <message>
        <source>Target V</source>
        <translation>V pedido</translation>
    </message>
    <message>
        <source>Largest |V| during the turn</source>
        <translation>Maior |V| durante o giro</translation>
    </message>
    <message>
        <source>Largest |W| while driving straight</source>
        <translation>Maior |W| andando em linha reta</translation>
    </message>
    <message>
        <source>Time at the PWM limit, left / right</source>
        <translation>Tempo no limite do PWM, esquerdo / direito</translation>
    </message>
    <message>
        <source>Angular speed W [rad/s]</source>
        <translation>Velocidade angular W [rad/s]</translation>
    </message>
    <message>
        <source>Linear speed V [m/s]</source>
        <translation>Velocidade linear V [m/s]</translation>
    </message>
    <message>
        <source>W reference (after the ramp)</source>
        <translation>Referência de W (após a rampa)</translation>
    </message>
    <message>
        <source>V reference (after the ramp)</source>
        <translation>Referência de V (após a rampa)</translation>
    </message>
    <message>
        <source>W(t) of the simulated chair</source>
        <translation>W(t) da cadeira simulada</translation>
    </message>
    <message>
        <source>V(t) of the simulated chair</source>
        <translation>V(t) da cadeira simulada</translation>
    </message>
    <message>
        <source>Angular speed W(t) after “%1” from rest (W &gt; 0 turns right), both speed loops and motors simulated.</source>
        <translation>Velocidade angular W(t) após “%1” a partir do repouso (W &gt; 0 gira à direita), com as duas malhas de velocidade e os motores simulados.</translation>
    </message>
    <message>
        <source>Linear speed V(t) after “%1” from rest, both speed loops and motors simulated.</source>
        <translation>Velocidade linear V(t) após “%1” a partir do repouso, com as duas malhas de velocidade e os motores simulados.</translation>
    </message>
    <message>
        <source>Sip-and-puff decoder</source>
        <translation>Decodificador de sopro e sucção</translation>
    </message>
    <message>
        <source>Flow sensor full scale</source>
        <translation>Fundo de escala do sensor de fluxo</translation>
    </message>
    <message>
        <source>Pulse threshold</source>
        <translation>Limiar do pulso</translation>
    </message>
    <message>
        <source>Hysteresis</source>
        <translation>Histerese</translation>
    </message>
    <message>
        <source>Shortest gap that ends a pulse</source>
        <translation>Menor intervalo que encerra um pulso</translation>
    </message>
    <message>
        <source>%1 s (shorter dips belong to the pulse)</source>
        <translation>%1 s (quedas mais curtas pertencem ao pulso)</translation>
    </message>
    <message>
        <source>Window tolerance</source>
        <translation>Tolerância das janelas</translation>
    </message>
    <message>
        <source>± %1 s around each window centre</source>
        <translation>± %1 s em torno do centro de cada janela</translation>
    </message>
    <message>
        <source>Baseline drift tracking</source>
        <translation>Acompanhamento da deriva da linha de base</translation>
    </message>
    <message>
        <source>time constant %1 s while the flow is idle</source>
        <translation>constante de tempo de %1 s enquanto o fluxo está parado</translation>
    </message>
    <message>
        <source>off (the baseline stays 0)</source>
        <translation>desligado (a linha de base fica em 0)</translation>
    </message>
    <message>
        <source>%1 to %2 s</source>
        <translation>%1 a %2 s</translation>
    </message>
    <message>
        <source>Pulse</source>
        <translation>Pulso</translation>
    </message>
    <message>
        <source>Duration window</source>
        <translation>Janela de duração</translation>
    </message>
    <message>
        <source>Puff (positive flow)</source>
        <translation>Sopro (fluxo positivo)</translation>
    </message>
    <message>
        <source>Sip (negative flow)</source>
        <translation>Sucção (fluxo negativo)</translation>
    </message>
    <message>
        <source>short, %1 s</source>
        <translation>curto, %1 s</translation>
    </message>
    <message>
        <source>medium, %1 s</source>
        <translation>médio, %1 s</translation>
    </message>
    <message>
        <source>long, %1 s</source>
        <translation>longo, %1 s</translation>
    </message>
    <message>
        <source>A pulse's duration is measured between the threshold crossing and the fall below the hysteresis level; a pulse that falls in no window (too short, between windows, too long) is ignored.</source>
        <translation>A duração de um pulso é medida entre a passagem pelo limiar e a queda abaixo do nível de histerese; um pulso que não cai em nenhuma janela (curto demais, entre janelas, longo demais) é ignorado.</translation>
    </message>
    <message>
        <source>DSP parameter set</source>
        <translation>Conjunto de parâmetros do DSP</translation>
    </message>
    <message>
        <source>Id</source>
        <translation>Id</translation>
    </message>
    <message>
        <source>Key</source>
        <translation>Chave</translation>
    </message>
    <message>
        <source>Parameter-set hash (CRC-32)</source>
        <translation>Hash do conjunto de parâmetros (CRC-32)</translation>
    </message>
    <message>
        <source>Sign convention and definitions</source>
        <translation>Convenção de sinais e definições</translation>
    </message>
    <message>
        <source>Wheel speeds ωl, ωr [rad/s] are positive when the wheel rolls the chair forward.</source>
        <translation>As velocidades das rodas ωl, ωr [rad/s] são positivas quando a roda leva a cadeira para a frente.</translation>
    </message>
    <message>
        <source>V = R/2 (ωl + ωr): linear speed [m/s], positive forward.</source>
        <translation>V = R/2 (ωl + ωr): velocidade linear [m/s], positiva para a frente.</translation>
    </message>
    <message>
        <source>W = R/D (ωl − ωr): angular speed [rad/s], positive when the left wheel is faster, that is a turn to the right (clockwise seen from above); “left” sets W = −turn rate, “right” W = +turn rate.</source>
        <translation>W = R/D (ωl − ωr): velocidade angular [rad/s], positiva quando a roda esquerda é mais rápida, ou seja, um giro à direita (sentido horário visto de cima); “esquerda” faz W = −taxa de giro, “direita” W = +taxa de giro.</translation>
    </message>
    <message>
        <source>The motor models and the speed loops work on the motor-shaft speed, m times the wheel speed.</source>
        <translation>Os modelos dos motores e as malhas de velocidade trabalham sobre a velocidade do eixo do motor, m vezes a velocidade da roda.</translation>
    </message>
    <message>
        <source>Metrics</source>
        <translation>Métricas</translation>
    </message>
    <message>
        <source>Cannot write the chair report: %1</source>
        <translation>Não é possível gerar o relatório da cadeira: %1</translation>
    </message>
    <message>
        <source>Wheelchair report: %1</source>
        <translation>Relatório da cadeira de rodas: %1</translation>
    </message>
    <message>
        <source>Wheelchair report</source>
        <translation>Relatório da cadeira de rodas</translation>
    </message>
    <message>
        <source>%1 · speed loops, sip-and-puff decoder and DSP parameter set · %2 · Rehab Control Workbench %3</source>
        <translation>%1 · malhas de velocidade, decodificador de sopro e sucção e conjunto de parâmetros do DSP · %2 · Rehab Control Workbench %3</translation>
    </message>
    <message>
        <source>Chair file</source>
        <translation>Arquivo da cadeira</translation>
    </message>
    <message>
        <source>DSP parameter-set hash (CRC-32)</source>
        <translation>Hash do conjunto de parâmetros do DSP (CRC-32)</translation>
    </message>
    <message>
        <source>The CRC-32 is the protocol's hash of the DSP parameter set (what the device reports after a push); the SHA-256 covers the chair file as the workbench writes it, the motor models and controller kinds included.</source>
        <translation>O CRC-32 é o hash do protocolo para o conjunto de parâmetros do DSP (o que o dispositivo informa após um envio); o SHA-256 cobre o arquivo da cadeira como a bancada o grava, incluindo os modelos dos motores e os tipos de controlador.</translation>
    </message>
    <message>
        <source>Stable Kp [V/(rad/s)], continuous loop</source>
        <translation>Kp estável [V/(rad/s)], malha contínua</translation>
    </message>
    <message>
        <source>Stable Kp [V/(rad/s)], digital loop at Ts</source>
        <translation>Kp estável [V/(rad/s)], malha digital com Ts</translation>
    </message>
    <message>
        <source>The digital loop is stable with Kp = %1; the nearest stability boundary is at Kp = %2.</source>
        <translation>A malha digital é estável com Kp = %1; a fronteira de estabilidade mais próxima está em Kp = %2.</translation>
    </message>
    <message>
        <source>a reading of %1 (in the sensor's own unit)</source>
        <translation>uma leitura de %1 (na unidade do próprio sensor)</translation>
    </message>
    <message>
        <source>%1 % of full scale</source>
        <translation>%1 % do fundo de escala</translation>
    </message>
    <message>
        <source>%1 % of full scale: a pulse ends below %2 % of full scale</source>
        <translation>%1 % do fundo de escala: um pulso termina abaixo de %2 % do fundo de escala</translation>
    </message>
    <message>
        <source>The values as the workbench pushes them and the chair's controller holds them. After a push the controller reports a check code of its set: it must be %1.</source>
        <translation>Os valores como a bancada os envia e o controlador da cadeira os guarda. Após um envio o controlador informa um código de verificação do seu conjunto: deve ser %1.</translation>
    </message>
    <message>
        <source>ωl = V/R + D W/(2R), ωr = V/R − D W/(2R): the wheel speeds that give V and W.</source>
        <translation>ωl = V/R + D W/(2R), ωr = V/R − D W/(2R): as velocidades das rodas que dão V e W.</translation>
    </message>
    <message>
        <source>Rehab Control Workbench %1 · %2 · session of %3 · parameter set %4</source>
        <translation>Rehab Control Workbench %1 · %2 · sessão de %3 · conjunto de parâmetros %4</translation>
    </message>
    <message>
        <source>Steady-state error [V]</source>
        <translation>Erro em regime permanente [V]</translation>
    </message>
    <message>
        <source>%1 V at %2 s</source>
        <translation>%1 V em %2 s</translation>
    </message>
    <message>
        <source>Rehab Control Workbench %1 · %2 · session of %3</source>
        <translation>Rehab Control Workbench %1 · %2 · sessão de %3</translation>
    </message>
    <message>
        <source>Characters sent to the stimulator</source>
        <translation>Caracteres enviados ao estimulador</translation>
    </message>
    <message>
        <source>1/s</source>
        <translation>1/s</translation>
    </message>
    <message>
        <source>The last column is exactly what the stimulator receives: 11 characters in the firmware's own notation, with a decimal point; the value column is the full-precision result.</source>
        <translation>A última coluna é exatamente o que o estimulador recebe: 11 caracteres na notação do próprio firmware, com ponto decimal; a coluna de valor é o resultado com precisão total.</translation>
    </message>
    <message>
        <source>%1 (log2(range / precision) = %2)</source>
        <translation>%1 (log2(faixa / precisão) = %2)</translation>
    </message>
    <message>
        <source>%1 (log2(range × static gain / precision) = %2)</source>
        <translation>%1 (log2(faixa × ganho estático / precisão) = %2)</translation>
    </message>
    <message>
        <source>(not given)</source>
        <translation>(não informado)</translation>
    </message>
    <message>
        <source>Prepared by</source>
        <translation>Elaborado por</translation>
    </message>
    <message>
        <source>Clinic</source>
        <translation>Clínica</translation>
    </message>
    <message>
        <source>Session date</source>
        <translation>Data da sessão</translation>
    </message>
    <message>
        <source>Prepared by:</source>
        <translation>Elaborado por:</translation>
    </message>
    <message>
        <source>Prepared by: %1</source>
        <translation>Elaborado por: %1</translation>
    </message>
    <message>
        <source>Signature</source>
        <translation>Assinatura</translation>
    </message>
    <message>
        <source>Date</source>
        <translation>Data</translation>
    </message>
    <message>
        <source>sensor unit</source>
        <translation>unidade do sensor</translation>
    </message>
    <message>
        <source>A value cannot be sent to the stimulator as the firmware reads it.</source>
        <translation>Um valor não pode ser enviado ao estimulador do modo como o firmware o lê.</translation>
    </message>
    <message>
        <source>The firmware would ask for more stimulus than you allow.</source>
        <translation>O firmware pediria mais estímulo do que você permite.</translation>
    </message>
    <message>
        <source>What the stimulator would do could not be checked.</source>
        <translation>Não foi possível verificar o que o estimulador faria.</translation>
    </message>
    <message>
        <source>This simulation asks for more than the D/A can give; see what the stimulator does.</source>
        <translation>Esta simulação pede mais do que o D/A pode dar; veja o que o estimulador faz.</translation>
    </message>
    <message>
        <source>Do not send: the design could not be checked.</source>
        <translation>Não envie: o projeto não pôde ser verificado.</translation>
    </message>
    <message>
        <source>The design can be sent to the stimulator.</source>
        <translation>O projeto pode ser enviado ao estimulador.</translation>
    </message>
    <message>
        <source>As the PIC18F4520 firmware runs these gains (10-bit converters, 32-bit float, derivative on the measurement, the gains as read from their 11 characters, Timer 0's period), every device check passes: D/A range, clinical output limit, the values sent, Timer 0.</source>
        <translation>Como o firmware do PIC18F4520 executa estes ganhos (conversores de 10 bits, float de 32 bits, derivada sobre a medida, os ganhos como lidos de seus 11 caracteres, o período do Timer 0), todas as verificações do dispositivo passam: faixa do D/A, limite clínico de saída, os valores enviados, Timer 0.</translation>
    </message>
    <message>
        <source>Do not send this design to the stimulator.</source>
        <translation>Não envie este projeto ao estimulador.</translation>
    </message>
    <message>
        <source>As the PIC18F4520 firmware runs these gains, the device checks listed below fail, whatever simulation preset is shown.</source>
        <translation>Como o firmware do PIC18F4520 executa estes ganhos, as verificações do dispositivo listadas abaixo falham, qualquer que seja a predefinição de simulação exibida.</translation>
    </message>
    <message>
        <source>ideal</source>
        <translation>ideal</translation>
    </message>
    <message>
        <source>firmware (PIC18F4520)</source>
        <translation>firmware (PIC18F4520)</translation>
    </message>
    <message>
        <source>custom</source>
        <translation>personalizada</translation>
    </message>
    <message>
        <source>Settling time: the first instant after which every sample stays within ±%1 % of y_f (relative to the change from the start to y_f); when that is true for less than the last %2 % of the simulated time, the response is still on its way and reads "not settled".</source>
        <translation>Tempo de estabelecimento: o primeiro instante a partir do qual todas as amostras ficam dentro de ±%1 % de y_f (relativo à variação entre o início e y_f); quando isso vale por menos que os últimos %2 % do tempo simulado, a resposta ainda está a caminho e aparece como "não estabelecido".</translation>
    </message>
    <message>
        <source>Each patient of the family will be a dot here: its settling time and overshoot.</source>
        <translation>Cada paciente da família será um ponto aqui: seu tempo de estabelecimento e seu sobressinal.</translation>
    </message>
    <message>
        <source>Not settled within %1 s (%2), drawn at the end</source>
        <translation>Não estabelecidos em %1 s (%2), desenhados no fim</translation>
    </message>
    <message>
        <source>Requested settling time te = %1 s</source>
        <translation>Tempo de estabelecimento pedido te = %1 s</translation>
    </message>
    <message>
        <source>Accepted up to %1 s (te + %2 % tolerance)</source>
        <translation>Aceito até %1 s (te + %2 % de tolerância)</translation>
    </message>
    <message>
        <source>Fastest %1 s</source>
        <translation>Mais rápido %1 s</translation>
    </message>
    <message>
        <source>Slowest settled %1 s</source>
        <translation>Mais lento estabelecido %1 s</translation>
    </message>
    <message>
        <source>As the stimulator runs it (firmware preset), for comparison</source>
        <translation>Como o estimulador a executa (predefinição firmware), para comparação</translation>
    </message>
    <message>
        <source>Ideal loop (as the design assumes), for comparison</source>
        <translation>Malha ideal (como o projeto supõe), para comparação</translation>
    </message>
    <message>
        <source>y(t), %1 simulation: %2</source>
        <translation>y(t), simulação %1: %2</translation>
    </message>
    <message>
        <source>%1: settling time %2, overshoot %3 %</source>
        <translation>%1: tempo de estabelecimento %2, sobressinal %3 %</translation>
    </message>
    <message>
        <source>The recovery file is damaged (%1 at byte %2).</source>
        <translation>O arquivo de recuperação está danificado (%1 no byte %2).</translation>
    </message>
    <message>
        <source>This is not a recovery file of Rehab Control Workbench.</source>
        <translation>Este não é um arquivo de recuperação do Rehab Control Workbench.</translation>
    </message>
    <message>
        <source>The recovery file has format version %1; this version reads %2.</source>
        <translation>O arquivo de recuperação tem a versão de formato %1; esta versão lê a %2.</translation>
    </message>
    <message>
        <source>The chair in the recovery file cannot be read: %1</source>
        <translation>A cadeira no arquivo de recuperação não pode ser lida: %1</translation>
    </message>
    <message>
        <source>Gain margin</source>
        <translation>Margem de ganho</translation>
    </message>
    <message>
        <source>%1 (%2 dB)</source>
        <translation>%1 (%2 dB)</translation>
    </message>
    <message>
        <source>none (the phase never reaches −180°)</source>
        <translation>nenhuma (a fase nunca chega a −180°)</translation>
    </message>
    <message>
        <source>How many times the loop gain may grow before the loop becomes unstable: 1/|L| where the phase is −180°. At least %1 dB is usual.</source>
        <translation>Quantas vezes o ganho da malha pode crescer antes de a malha ficar instável: 1/|L| onde a fase é −180°. O usual é pelo menos %1 dB.</translation>
    </message>
    <message>
        <source>Phase crossover ω180</source>
        <translation>Cruzamento de fase ω180</translation>
    </message>
    <message>
        <source>The frequency where the phase of L is −180°.</source>
        <translation>A frequência onde a fase de L é −180°.</translation>
    </message>
    <message>
        <source>Phase margin</source>
        <translation>Margem de fase</translation>
    </message>
    <message>
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <source>none (|L| never reaches 1)</source>
        <translation>nenhuma (|L| nunca chega a 1)</translation>
    </message>
    <message>
        <source>180° + the phase of L where |L| = 1. At least %1° is usual.</source>
        <translation>180° + a fase de L onde |L| = 1. O usual é pelo menos %1°.</translation>
    </message>
    <message>
        <source>Gain crossover ωc</source>
        <translation>Cruzamento de ganho ωc</translation>
    </message>
    <message>
        <source>The frequency where |L| = 1 (0 dB).</source>
        <translation>A frequência onde |L| = 1 (0 dB).</translation>
    </message>
    <message>
        <source>Delay margin</source>
        <translation>Margem de atraso</translation>
    </message>
    <message>
        <source>none (no positive phase margin)</source>
        <translation>nenhuma (sem margem de fase positiva)</translation>
    </message>
    <message>
        <source>The extra delay in the loop that makes it unstable: phase margin / ωc.</source>
        <translation>O atraso extra na malha que a torna instável: margem de fase / ωc.</translation>
    </message>
    <message>
        <source>Sensitivity peak Ms</source>
        <translation>Pico de sensibilidade Ms</translation>
    </message>
    <message>
        <source>The largest amplification of a disturbance, max |1/(1 + L)|. At most %1 is usual.</source>
        <translation>A maior amplificação de uma perturbação, máx |1/(1 + L)|. O usual é no máximo %1.</translation>
    </message>
    <message>
        <source>Modulus margin 1/Ms</source>
        <translation>Margem de módulo 1/Ms</translation>
    </message>
    <message>
        <source>The shortest distance from the Nyquist curve to −1.</source>
        <translation>A menor distância da curva de Nyquist a −1.</translation>
    </message>
    <message>
        <source>Closed-loop bandwidth</source>
        <translation>Largura de banda em malha fechada</translation>
    </message>
    <message>
        <source>none below the Nyquist frequency</source>
        <translation>nenhuma abaixo da frequência de Nyquist</translation>
    </message>
    <message>
        <source>Where the closed loop L/(1 + L) falls 3 dB below its static gain.</source>
        <translation>Onde a malha fechada L/(1 + L) cai 3 dB abaixo do seu ganho estático.</translation>
    </message>
    <message>
        <source>Closed loop</source>
        <translation>Malha fechada</translation>
    </message>
    <message>
        <source>stable</source>
        <translation>estável</translation>
    </message>
    <message>
        <source>UNSTABLE (poles on or outside the unit circle: %1)</source>
        <translation>INSTÁVEL (polos sobre ou fora do círculo unitário: %1)</translation>
    </message>
    <message>
        <source>Whether every closed-loop pole lies inside the unit circle.</source>
        <translation>Se todos os polos de malha fechada estão dentro do círculo unitário.</translation>
    </message>
    <message>
        <source>Stable closed loop.</source>
        <translation>Malha fechada estável.</translation>
    </message>
    <message>
        <source>Unstable closed loop: poles on or outside the unit circle: %1.</source>
        <translation>Malha fechada instável: polos sobre ou fora do círculo unitário: %1.</translation>
    </message>
    <message>
        <source>Frequency [rad/s]</source>
        <translation>Frequência [rad/s]</translation>
    </message>
    <message>
        <source>|L| [dB]</source>
        <translation>|L| [dB]</translation>
    </message>
    <message>
        <source>No loop to draw.</source>
        <translation>Nenhuma malha para desenhar.</translation>
    </message>
    <message>
        <source>|L(e^jωTs)| [dB]</source>
        <translation>|L(e^jωTs)| [dB]</translation>
    </message>
    <message>
        <source>0 dB</source>
        <translation>0 dB</translation>
    </message>
    <message>
        <source>ωc = %1</source>
        <translation>ωc = %1</translation>
    </message>
    <message>
        <source>ω180 = %1</source>
        <translation>ω180 = %1</translation>
    </message>
    <message>
        <source>GM = %1 dB</source>
        <translation>MG = %1 dB</translation>
    </message>
    <message>
        <source>arg L [°]</source>
        <translation>arg L [°]</translation>
    </message>
    <message>
        <source>arg L(e^jωTs)</source>
        <translation>arg L(e^jωTs)</translation>
    </message>
    <message>
        <source>PM = %1°</source>
        <translation>MF = %1°</translation>
    </message>
    <message>
        <source>−180°</source>
        <translation>−180°</translation>
    </message>
    <message>
        <source>Re L</source>
        <translation>Re L</translation>
    </message>
    <message>
        <source>Im L</source>
        <translation>Im L</translation>
    </message>
    <message>
        <source>L(e^jωTs), 0 &lt; ω ≤ π/Ts</source>
        <translation>L(e^jωTs), 0 &lt; ω ≤ π/Ts</translation>
    </message>
    <message>
        <source>negative frequencies</source>
        <translation>frequências negativas</translation>
    </message>
    <message>
        <source>unit circle</source>
        <translation>círculo unitário</translation>
    </message>
    <message>
        <source>1/Ms = %1 around −1</source>
        <translation>1/Ms = %1 em torno de −1</translation>
    </message>
    <message>
        <source>nearest to −1 at %1</source>
        <translation>mais perto de −1 em %1</translation>
    </message>
    <message>
        <source>nearest point</source>
        <translation>ponto mais próximo</translation>
    </message>
    <message>
        <source>−1</source>
        <translation>−1</translation>
    </message>
    <message>
        <source>After the D/A</source>
        <translation>Após o D/A</translation>
    </message>
    <message>
        <source>Largest u %1 V</source>
        <translation>Maior u %1 V</translation>
    </message>
    <message>
        <source>Stability margins</source>
        <translation>Margens de estabilidade</translation>
    </message>
    <message>
        <source>Figure 3. Bode magnitude of the digital loop L, with the gain crossover ωc, the phase crossover ω180 and the gain margin.</source>
        <translation>Figura 3. Módulo de Bode da malha digital L, com o cruzamento de ganho ωc, o cruzamento de fase ω180 e a margem de ganho.</translation>
    </message>
    <message>
        <source>Figure 4. Bode phase of the digital loop L, with the phase margin at ωc.</source>
        <translation>Figura 4. Fase de Bode da malha digital L, com a margem de fase em ωc.</translation>
    </message>
    <message>
        <source>The patient study in the recovery file cannot be read: %1</source>
        <translation>O estudo do paciente no arquivo de recuperação não pode ser lido: %1</translation>
    </message>
    <message>
        <source>The digital loop L(z) = C(z) G(z): the PID law with the gains sent, on the patient's model sampled at Ts, broken at the stimulus; the stimulus computed from a sample reaches the patient %1 ms after it (computation delay).</source>
        <translation>A malha digital L(z) = C(z) G(z): a lei PID com os ganhos enviados, sobre o modelo do paciente amostrado em Ts, aberta no estímulo; o estímulo calculado a partir de uma amostra chega ao paciente %1 ms depois dela (atraso de computação).</translation>
    </message>
    <message>
        <source>The digital loop L(z) = C(z) G(z): the PID law with the gains sent, on the patient's model sampled at Ts, broken at the stimulus (no computation delay).</source>
        <translation>A malha digital L(z) = C(z) G(z): a lei PID com os ganhos enviados, sobre o modelo do paciente amostrado em Ts, aberta no estímulo (sem atraso de computação).</translation>
    </message>
    <message>
        <source>The recovery file was written by an older version of the workbench (format %1) and cannot be restored; open the patient and chair files you saved instead.</source>
        <translation>O arquivo de recuperação foi gravado por uma versão mais antiga do programa (formato %1) e não pode ser restaurado; abra os arquivos de paciente e de cadeira que você salvou.</translation>
    </message>
    <message>
        <source>Computation delay [µs]</source>
        <translation>Atraso de computação [µs]</translation>
    </message>
    <message>
        <source>Sampling periods</source>
        <translation>Períodos de amostragem</translation>
    </message>
    <message>
        <source>Largest delay that keeps it: %1 µs</source>
        <translation>Maior atraso que a mantém: %1 µs</translation>
    </message>
    <message>
        <source>The controller's own delay: %1 µs</source>
        <translation>Atraso do próprio controlador: %1 µs</translation>
    </message>
    <message>
        <source>Computing the timing study…</source>
        <translation>Calculando o estudo de temporização…</translation>
    </message>
    <message>
        <source>Sweep points</source>
        <translation>Pontos da varredura</translation>
    </message>
    <message>
        <source>Specification: at most %1</source>
        <translation>Especificação: no máximo %1</translation>
    </message>
    <message>
        <source>Phase margin [°]</source>
        <translation>Margem de fase [°]</translation>
    </message>
    <message>
        <source>Usual minimum: %1°</source>
        <translation>Mínimo usual: %1°</translation>
    </message>
    <message>
        <source>%1 µs (%2 periods)</source>
        <translation>%1 µs (%2 períodos)</translation>
    </message>
    <message>
        <source>Sampling period: %1 µs</source>
        <translation>Período de amostragem: %1 µs</translation>
    </message>
    <message>
        <source>Specification: settling within %1, overshoot at most %2</source>
        <translation>Especificação: tempo de estabelecimento de até %1, sobressinal de no máximo %2</translation>
    </message>
    <message>
        <source>Largest delay that keeps it:</source>
        <translation>Maior atraso que a mantém:</translation>
    </message>
    <message>
        <source> (the whole sweep)</source>
        <translation> (toda a varredura)</translation>
    </message>
    <message>
        <source>Not met even without delay.</source>
        <translation>Não atendida nem sem atraso.</translation>
    </message>
    <message>
        <source>The controller's own delay: %1, settling time %2</source>
        <translation>Atraso do próprio controlador: %1, tempo de estabelecimento %2</translation>
    </message>
    <message>
        <source>Jitter from %1 to %2 µs, %3 runs, seed %4</source>
        <translation>Jitter de %1 a %2 µs, %3 simulações, semente %4</translation>
    </message>
    <message>
        <source>Meeting the specification: &lt;b&gt;%1 %&lt;/b&gt;</source>
        <translation>Atendendo à especificação: &lt;b&gt;%1 %&lt;/b&gt;</translation>
    </message>
    <message>
        <source>Settling time [s]:</source>
        <translation>Tempo de estabelecimento [s]:</translation>
    </message>
    <message>
        <source>Overshoot [%]:</source>
        <translation>Sobressinal [%]:</translation>
    </message>
    <message>
        <source>Computed in %1 ms.</source>
        <translation>Calculado em %1 ms.</translation>
    </message>
    <message>
        <source>Timing</source>
        <translation>Atraso</translation>
    </message>
    <message>
        <source>The design above run with the controller's output arriving later after each sample (its computation and conversion time), constant and drawn at random each sample (jitter): how late the controller can be and still meet the specification.</source>
        <translation>O projeto acima simulado com a saída do controlador chegando mais tarde após cada amostra (o seu tempo de computação e conversão), constante e sorteado a cada amostra (jitter): quanto o controlador pode atrasar e ainda atender à especificação.</translation>
    </message>
    <message>
        <source>Sampling period</source>
        <translation>Período de amostragem</translation>
    </message>
    <message>
        <source>%1 µs</source>
        <translation>%1 µs</translation>
    </message>
    <message>
        <source>Specification</source>
        <translation>Especificação</translation>
    </message>
    <message>
        <source>settling within %1 s, overshoot at most %2 %</source>
        <translation>tempo de estabelecimento de até %1 s, sobressinal de no máximo %2 %</translation>
    </message>
    <message>
        <source>Constant delays studied</source>
        <translation>Atrasos constantes estudados</translation>
    </message>
    <message>
        <source>%1, from 0 to %2</source>
        <translation>%1, de 0 a %2</translation>
    </message>
    <message>
        <source>Largest delay that keeps it</source>
        <translation>Maior atraso que a mantém</translation>
    </message>
    <message>
        <source>none: not met even without delay</source>
        <translation>nenhum: não atendida nem sem atraso</translation>
    </message>
    <message>
        <source>The controller's own delay</source>
        <translation>Atraso do próprio controlador</translation>
    </message>
    <message>
        <source>%1, settling time %2</source>
        <translation>%1, tempo de estabelecimento %2</translation>
    </message>
    <message>
        <source>Jitter</source>
        <translation>Jitter</translation>
    </message>
    <message>
        <source>%1 .. %2 µs, %3 runs, seed %4</source>
        <translation>%1 .. %2 µs, %3 simulações, semente %4</translation>
    </message>
    <message>
        <source>Runs meeting the specification</source>
        <translation>Simulações que atendem à especificação</translation>
    </message>
    <message>
        <source>Settling time with jitter [s]</source>
        <translation>Tempo de estabelecimento com jitter [s]</translation>
    </message>
    <message>
        <source>Overshoot with jitter [%]</source>
        <translation>Sobressinal com jitter [%]</translation>
    </message>
    <message>
        <source>Figure 5. Settling time against the computation delay, with the specification's limit, the jitter runs at their mean delay and the largest delay that keeps the specification.</source>
        <translation>Figura 5. Tempo de estabelecimento em função do atraso de computação, com o limite da especificação, as simulações com jitter no seu atraso médio e o maior atraso que mantém a especificação.</translation>
    </message>
    <message>
        <source>Constant delay</source>
        <translation>Atraso constante</translation>
    </message>
    <message>
        <source>With jitter (%1 runs)</source>
        <translation>Com jitter (%1 simulações)</translation>
    </message>
    <message>
        <source>The microcontroller cannot compute the control in one sampling period.</source>
        <translation>O microcontrolador não consegue calcular o controle dentro de um período de amostragem.</translation>
    </message>
    <message>
        <source>The control leaves the microcontroller almost no free time.</source>
        <translation>O controle deixa o microcontrolador quase sem tempo livre.</translation>
    </message>
    <message>
        <source>The A/D converter's clock is outside the microcontroller's data sheet.</source>
        <translation>O clock do conversor A/D está fora da folha de dados do microcontrolador.</translation>
    </message>
    <message>
        <source>Computation delay</source>
        <translation>Atraso de computação</translation>
    </message>
    <message>
        <source>Margins of L(z) = C(z) G(z), the loop broken at the motor input, with a computation delay of %1 µs:</source>
        <translation>Margens de L(z) = C(z) G(z), a malha aberta na entrada do motor, com um atraso de computação de %1 µs:</translation>
    </message>
    <message>
        <source>Every margin meets the usual rules (gain margin ≥ %1 dB, phase margin ≥ %2°, Ms ≤ %3).</source>
        <translation>Todas as margens atendem às regras usuais (margem de ganho ≥ %1 dB, margem de fase ≥ %2°, Ms ≤ %3).</translation>
    </message>
    <message>
        <source>%1 µs (%2): from the A/D sample to the D/A write</source>
        <translation>%1 µs (%2): da amostra do A/D à escrita no D/A</translation>
    </message>
    <message>
        <source>The interrupt routine's time</source>
        <translation>O tempo da rotina de interrupção</translation>
    </message>
    <message>
        <source>The PIC18F4520 firmware reads the A/D, computes the PID law in 32-bit software floating point and writes the D/A in its Timer 0 interrupt, at %1 MHz (one instruction cycle = 4 clocks; TAD = %2 µs). Float costs: Microchip AN575's published worst cases, an upper bound for the PIC18.</source>
        <translation>O firmware do PIC18F4520 lê o A/D, calcula a lei PID em ponto flutuante de 32 bits por software e escreve no D/A na interrupção do Timer 0, a %1 MHz (um ciclo de instrução = 4 clocks; TAD = %2 µs). Custos de float: os piores casos publicados na nota AN575 da Microchip, um limite superior para o PIC18.</translation>
    </message>
    <message>
        <source>%1 × %2 = %3 cycles, %4 µs</source>
        <translation>%1 × %2 = %3 ciclos, %4 µs</translation>
    </message>
    <message>
        <source>Total</source>
        <translation>Total</translation>
    </message>
    <message>
        <source>%1 cycles, %2 µs (from %3 to %4 µs)</source>
        <translation>%1 ciclos, %2 µs (de %3 a %4 µs)</translation>
    </message>
    <message>
        <source>%1 µs: %2 % idle</source>
        <translation>%1 µs: %2 % livre</translation>
    </message>
    <message>
        <source>DSP speed-loop interrupt (both motors, this law)</source>
        <translation>Interrupção das malhas de velocidade no DSP (dois motores, esta lei)</translation>
    </message>
    <message>
        <source>%1 µs, %2 % of Ts</source>
        <translation>%1 µs, %2 % de Ts</translation>
    </message>
    <message>
        <source>%1 µs: overrun, the routine takes up to %2 periods</source>
        <translation>%1 µs: estouro, a rotina leva até %2 períodos</translation>
    </message>
    <message>
        <source>Stopping distance</source>
        <translation>Distância de parada</translation>
    </message>
    <message>
        <source>After “stop” from the command speed, at the chair's deceleration ramp of %1 m/s² on the V reference, both speed loops and motors simulated: the path from the command to standstill (both wheels below 1 mm/s).</source>
        <translation>Após “parar” a partir da velocidade do comando, com a rampa de desaceleração da cadeira de %1 m/s² na referência de V, as duas malhas de velocidade e os motores simulados: o percurso do comando até a parada (as duas rodas abaixo de 1 mm/s).</translation>
    </message>
    <message>
        <source>Direction</source>
        <translation>Sentido</translation>
    </message>
    <message>
        <source>Speed at “stop”</source>
        <translation>Velocidade ao “parar”</translation>
    </message>
    <message>
        <source>Time to standstill</source>
        <translation>Tempo até parar</translation>
    </message>
    <message>
        <source>reverse</source>
        <translation>ré</translation>
    </message>
    <message>
        <source>Over the allowed braking distance of %1 m: %2 m.</source>
        <translation>Acima da distância de frenagem permitida de %1 m: %2 m.</translation>
    </message>
    <message>
        <source>Within the allowed braking distance of %1 m.</source>
        <translation>Dentro da distância de frenagem permitida de %1 m.</translation>
    </message>
    <message>
        <source>The power-chair manuals ask for a braking-distance test on the chair after every change of the deceleration; this is the simulated value to compare with.</source>
        <translation>Os manuais de cadeiras motorizadas pedem um teste de distância de frenagem na cadeira após cada mudança da desaceleração; este é o valor simulado para comparar.</translation>
    </message>
    <message>
        <source>Stimulation</source>
        <translation>Estimulação</translation>
    </message>
    <message>
        <source>How the controller's output becomes pulses on the skin: the stimulator's modulation law, the patient's recruitment curve, and every pulse checked against the patient's safety envelope (a pulse outside a limit is refused, never clamped).</source>
        <translation>Como a saída do controlador vira pulsos na pele: a lei de modulação do estimulador, a curva de recrutamento do paciente e cada pulso verificado contra o envelope de segurança do paciente (um pulso fora de um limite é recusado, nunca limitado em silêncio).</translation>
    </message>
    <message>
        <source>pulse width, %1 .. %2 µs</source>
        <translation>largura de pulso, %1 .. %2 µs</translation>
    </message>
    <message>
        <source>current, %1 .. %2 mA</source>
        <translation>corrente, %1 .. %2 mA</translation>
    </message>
    <message>
        <source>frequency, %1 .. %2 Hz</source>
        <translation>frequência, %1 .. %2 Hz</translation>
    </message>
    <message>
        <source>Modulated by the D/A voltage</source>
        <translation>Modulado pela tensão do D/A</translation>
    </message>
    <message>
        <source>Fixed pulse</source>
        <translation>Pulso fixo</translation>
    </message>
    <message>
        <source>%1 µs, %2 mA, %3 Hz, biphasic with a %4 µs gap</source>
        <translation>%1 µs, %2 mA, %3 Hz, bifásico com intervalo de %4 µs</translation>
    </message>
    <message>
        <source>%1 µs, %2 mA, %3 Hz, monophasic</source>
        <translation>%1 µs, %2 mA, %3 Hz, monofásico</translation>
    </message>
    <message>
        <source>Recruitment curve</source>
        <translation>Curva de recrutamento</translation>
    </message>
    <message>
        <source>threshold %1 µs, saturation %2 µs at %3 mA, plateau force %4 N</source>
        <translation>limiar %1 µs, saturação %2 µs a %3 mA, força de platô %4 N</translation>
    </message>
    <message>
        <source>Limits set by</source>
        <translation>Limites definidos por</translation>
    </message>
    <message>
        <source>(not entered)</source>
        <translation>(não informado)</translation>
    </message>
    <message>
        <source>largest pulse %1 %2 of %3 %2: margin %4 %</source>
        <translation>maior pulso %1 %2 de %3 %2: margem %4 %</translation>
    </message>
    <message>
        <source>Safety envelope</source>
        <translation>Envelope de segurança</translation>
    </message>
    <message>
        <source>within every limit</source>
        <translation>dentro de todos os limites</translation>
    </message>
    <message>
        <source>REFUSED: %1</source>
        <translation>RECUSADO: %1</translation>
    </message>
    <message>
        <source>Settling time, linearized</source>
        <translation>Tempo de estabelecimento, linearizado</translation>
    </message>
    <message>
        <source>Settling time, without linearization</source>
        <translation>Tempo de estabelecimento, sem linearização</translation>
    </message>
    <message>
        <source>Pulse width [µs]</source>
        <translation>Largura de pulso [µs]</translation>
    </message>
    <message>
        <source>Force [N]</source>
        <translation>Força [N]</translation>
    </message>
    <message>
        <source>The patient's recruitment curve: force against pulse width at the fixed current, with its threshold and saturation.</source>
        <translation>A curva de recrutamento do paciente: força em função da largura de pulso na corrente fixa, com o limiar e a saturação.</translation>
    </message>
    <message>
        <source>The current design is simulated here, by itself, on a family of patients around this one.</source>
        <translation>O projeto atual é simulado aqui, sozinho, em uma família de pacientes em torno deste.</translation>
    </message>
    <message>
        <source>The current design is simulated here, by itself, while the muscle tires.</source>
        <translation>O projeto atual é simulado aqui, sozinho, enquanto o músculo se cansa.</translation>
    </message>
    <message>
        <source>NOT CHECKED: %1</source>
        <translation>NÃO VERIFICADO: %1</translation>
    </message>
    <message>
        <source>Not simulated</source>
        <translation>Não simulado</translation>
    </message>
    <message>
        <source>Driving profiles</source>
        <translation>Perfis de condução</translation>
    </message>
    <message>
        <source>What the clinician set for each user or situation; the active profile is the one pushed to the chair. The braking check stops from each profile's top speeds at its deceleration and tremor damping.</source>
        <translation>O que o clínico definiu para cada usuário ou situação; o perfil ativo é o enviado para a cadeira. A verificação de frenagem para a partir das velocidades máximas de cada perfil, com sua desaceleração e amortecimento de tremor.</translation>
    </message>
    <message>
        <source>active</source>
        <translation>ativo</translation>
    </message>
    <message>
        <source>attendant</source>
        <translation>acompanhante</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>%1 / %2 m, limit %3 m%4</source>
        <translation>%1 / %2 m, limite de %3 m%4</translation>
    </message>
    <message>
        <source>: OVER</source>
        <translation>: ACIMA</translation>
    </message>
    <message>
        <source>Profile “%1” needs %2 m to stop, more than its limit of %3 m.</source>
        <translation>O perfil “%1” precisa de %2 m para parar, mais que o seu limite de %3 m.</translation>
    </message>
    <message>
        <source>%1 / %2 m/s, %3 rad/s</source>
        <translation>%1 / %2 m/s, %3 rad/s</translation>
    </message>
    <message>
        <source>%1 / %2 m/s²</source>
        <translation>%1 / %2 m/s²</translation>
    </message>
    <message>
        <source>%1 / %2 hPa</source>
        <translation>%1 / %2 hPa</translation>
    </message>
    <message>
        <source>%1 hPa, no hard level</source>
        <translation>%1 hPa, sem nível forte</translation>
    </message>
    <message>
        <source>Forward / reverse, turn</source>
        <translation>Frente / ré, giro</translation>
    </message>
    <message>
        <source>Accel. / decel.</source>
        <translation>Acel. / desacel.</translation>
    </message>
    <message>
        <source>Tremor damping</source>
        <translation>Amortec. tremor</translation>
    </message>
    <message>
        <source>Soft / hard threshold</source>
        <translation>Limiar suave / forte</translation>
    </message>
    <message>
        <source>Turn while moving</source>
        <translation>Gira andando</translation>
    </message>
    <message>
        <source>Stopping forward / reverse</source>
        <translation>Parada frente / ré</translation>
    </message>
    <message>
        <source>recruitment threshold ±%1 %, saturation ±%2 %, plateau ±%3 %</source>
        <translation>limiar de recrutamento ±%1 %, saturação ±%2 %, platô ±%3 %</translation>
    </message>
    <message>
        <source>%1 · %2 · %3</source>
        <translation>%1 · %2 · %3</translation>
    </message>
    <message>
        <source>threshold %1 µC ±%2 %, saturation %3 µC ±%4 %, plateau %5 N ±%6 % (the controller linearizes with the nominal curve)</source>
        <translation>limiar %1 µC ±%2 %, saturação %3 µC ±%4 %, platô %5 N ±%6 % (o controlador lineariza com a curva nominal)</translation>
    </message>
    <message>
        <source>no spread: every patient has the nominal curve (threshold %1 µC, saturation %2 µC, plateau %3 N)</source>
        <translation>sem dispersão: todos os pacientes têm a curva nominal (limiar %1 µC, saturação %2 µC, platô %3 N)</translation>
    </message>
    <message>
        <source>Never reaching the setpoint</source>
        <translation>Nunca alcançam a referência</translation>
    </message>
</context>
<context>
    <name>rehab::widgets::ChairPanel</name>
    <message>
        <source>%1 (%2 to %3 %4).</source>
        <translation>%1 (%2 a %3 %4).</translation>
    </message>
    <message>
        <source>Chair</source>
        <translation>Cadeira</translation>
    </message>
    <message>
        <source>Chair's name or serial number</source>
        <translation>Nome ou número de série da cadeira</translation>
    </message>
    <message>
        <source>The name stored in the chair file.</source>
        <translation>O nome gravado no arquivo da cadeira.</translation>
    </message>
    <message>
        <source>&amp;Name:</source>
        <translation>&amp;Nome:</translation>
    </message>
    <message>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <source>R: radius of the drive wheels</source>
        <translation>R: raio das rodas de tração</translation>
    </message>
    <message>
        <source>m</source>
        <translation>m</translation>
    </message>
    <message>
        <source>Wheel radius &amp;R:</source>
        <translation>Raio da roda &amp;R:</translation>
    </message>
    <message>
        <source>D: distance between the drive wheels (track width)</source>
        <translation>D: distância entre as rodas de tração (bitola)</translation>
    </message>
    <message>
        <source>Track width &amp;D:</source>
        <translation>Bitola &amp;D:</translation>
    </message>
    <message>
        <source> : 1</source>
        <translation> : 1</translation>
    </message>
    <message>
        <source>m: motor (encoder) turns per wheel turn; the motor models are of the motor shaft speed</source>
        <translation>m: voltas do motor (encoder) por volta da roda; os modelos dos motores são da velocidade do eixo do motor</translation>
    </message>
    <message>
        <source>&amp;Gear ratio m:</source>
        <translation>Relação de &amp;redução m:</translation>
    </message>
    <message>
        <source> V</source>
        <translation> V</translation>
    </message>
    <message>
        <source>Largest armature voltage the H-bridges apply (duty 1), usually the battery voltage</source>
        <translation>Maior tensão de armadura que as pontes H aplicam (ciclo de trabalho 1), normalmente a tensão da bateria</translation>
    </message>
    <message>
        <source>V</source>
        <translation>V</translation>
    </message>
    <message>
        <source>&amp;PWM limit:</source>
        <translation>Limite de &amp;PWM:</translation>
    </message>
    <message>
        <source> m/s</source>
        <translation> m/s</translation>
    </message>
    <message>
        <source>Limit on the linear speed V</source>
        <translation>Limite da velocidade linear V</translation>
    </message>
    <message>
        <source>m/s</source>
        <translation>m/s</translation>
    </message>
    <message>
        <source>Max &amp;speed:</source>
        <translation>Velocidade &amp;máxima:</translation>
    </message>
    <message>
        <source> rad/s</source>
        <translation> rad/s</translation>
    </message>
    <message>
        <source>Limit on the angular speed W</source>
        <translation>Limite da velocidade angular W</translation>
    </message>
    <message>
        <source>rad/s</source>
        <translation>rad/s</translation>
    </message>
    <message>
        <source>Max &amp;turn rate:</source>
        <translation>Velocidade de &amp;giro máxima:</translation>
    </message>
    <message>
        <source> m/s²</source>
        <translation> m/s²</translation>
    </message>
    <message>
        <source>Ramp on the reference of V: how fast the chair may speed up or slow down</source>
        <translation>Rampa na referência de V: quão rápido a cadeira pode acelerar ou frear</translation>
    </message>
    <message>
        <source>m/s²</source>
        <translation>m/s²</translation>
    </message>
    <message>
        <source>Max &amp;acceleration:</source>
        <translation>&amp;Aceleração máxima:</translation>
    </message>
    <message>
        <source> rad/s²</source>
        <translation> rad/s²</translation>
    </message>
    <message>
        <source>Ramp on the reference of W: how fast a turn may start or stop</source>
        <translation>Rampa na referência de W: quão rápido um giro pode começar ou parar</translation>
    </message>
    <message>
        <source>rad/s²</source>
        <translation>rad/s²</translation>
    </message>
    <message>
        <source>Max angular acc&amp;eleration:</source>
        <translation>Aceleração angu&amp;lar máxima:</translation>
    </message>
    <message>
        <source>Motors</source>
        <translation>Motores</translation>
    </message>
    <message>
        <source>Each motor as H(s) = K m / (T s + 1): armature voltage [V] to shaft speed [rad/s] (paper eq. 7).</source>
        <translation>Cada motor como H(s) = K m / (T s + 1): da tensão de armadura [V] à velocidade do eixo [rad/s] (eq. 7 do artigo).</translation>
    </message>
    <message>
        <source>&lt;b&gt;Left motor&lt;/b&gt;</source>
        <translation>&lt;b&gt;Motor esquerdo&lt;/b&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;Right motor&lt;/b&gt;</source>
        <translation>&lt;b&gt;Motor direito&lt;/b&gt;</translation>
    </message>
    <message>
        <source> rad/s/V</source>
        <translation> rad/s/V</translation>
    </message>
    <message>
        <source>K m: steady speed of the left motor per volt</source>
        <translation>K m: velocidade em regime do motor esquerdo por volt</translation>
    </message>
    <message>
        <source>K m: steady speed of the right motor per volt</source>
        <translation>K m: velocidade em regime do motor direito por volt</translation>
    </message>
    <message>
        <source>rad/s per V</source>
        <translation>rad/s por V</translation>
    </message>
    <message>
        <source>Gain K m:</source>
        <translation>Ganho K m:</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>T: time constant of the left motor (63 % of a step's final speed)</source>
        <translation>T: constante de tempo do motor esquerdo (63 % da velocidade final de um degrau)</translation>
    </message>
    <message>
        <source>T: time constant of the right motor (63 % of a step's final speed)</source>
        <translation>T: constante de tempo do motor direito (63 % da velocidade final de um degrau)</translation>
    </message>
    <message>
        <source>s</source>
        <translation>s</translation>
    </message>
    <message>
        <source>Time constant T:</source>
        <translation>Constante de tempo T:</translation>
    </message>
    <message>
        <source>The model in the paper's pole form b / (s + p), with b = K m / T and p = 1 / T (the paper's left motor: 318.7 / (s + 10.09)).</source>
        <translation>O modelo na forma de polo do artigo b / (s + p), com b = K m / T e p = 1 / T (o motor esquerdo do artigo: 318,7 / (s + 10,09)).</translation>
    </message>
    <message>
        <source>H(s) =</source>
        <translation>H(s) =</translation>
    </message>
    <message>
        <source>Identify from CSV…</source>
        <translation>Identificar a partir de CSV…</translation>
    </message>
    <message>
        <source>Fit the left motor's K m and T to a recorded voltage step (CSV: time [s], voltage [V], speed [rad/s]).</source>
        <translation>Ajusta K m e T do motor esquerdo a um degrau de tensão gravado (CSV: tempo [s], tensão [V], velocidade [rad/s]).</translation>
    </message>
    <message>
        <source>Fit the right motor's K m and T to a recorded voltage step (CSV: time [s], voltage [V], speed [rad/s]).</source>
        <translation>Ajusta K m e T do motor direito a um degrau de tensão gravado (CSV: tempo [s], tensão [V], velocidade [rad/s]).</translation>
    </message>
    <message>
        <source>Commands</source>
        <translation>Comandos</translation>
    </message>
    <message>
        <source>Speed V after "forward"</source>
        <translation>Velocidade V depois de "frente"</translation>
    </message>
    <message>
        <source>&amp;Cruise speed:</source>
        <translation>Velocidade de &amp;cruzeiro:</translation>
    </message>
    <message>
        <source>Speed |V| after "backward"</source>
        <translation>Velocidade |V| depois de "ré"</translation>
    </message>
    <message>
        <source>Re&amp;verse speed:</source>
        <translation>&amp;Velocidade de ré:</translation>
    </message>
    <message>
        <source>Turn rate |W| after "left" or "right"</source>
        <translation>Velocidade de giro |W| depois de "esquerda" ou "direita"</translation>
    </message>
    <message>
        <source>T&amp;urn rate:</source>
        <translation>Velocidade de gir&amp;o:</translation>
    </message>
    <message>
        <source>Turn &amp;while moving</source>
        <translation>Girar em &amp;movimento</translation>
    </message>
    <message>
        <source>Off: "left" and "right" turn on the spot (V = 0), the safer choice for a sip-and-puff user. On: they keep the current V and the chair curves.</source>
        <translation>Desligado: "esquerda" e "direita" giram no lugar (V = 0), a escolha mais segura para um usuário de sopro e sucção. Ligado: mantêm o V atual e a cadeira faz uma curva.</translation>
    </message>
    <message>
        <source>Cannot simulate or send these values: %1</source>
        <translation>Não é possível simular nem enviar estes valores: %1</translation>
    </message>
    <message>
        <source>Left motor identified from %1: %2 (fit %3 %).</source>
        <translation>Motor esquerdo identificado a partir de %1: %2 (ajuste %3 %).</translation>
    </message>
    <message>
        <source>Right motor identified from %1: %2 (fit %3 %).</source>
        <translation>Motor direito identificado a partir de %1: %2 (ajuste %3 %).</translation>
    </message>
    <message>
        <source>Identify the left motor</source>
        <translation>Identificar o motor esquerdo</translation>
    </message>
    <message>
        <source>Identify the right motor</source>
        <translation>Identificar o motor direito</translation>
    </message>
    <message>
        <source>CSV files: time, voltage, speed (*.csv *.txt);;All files (*)</source>
        <translation>Arquivos CSV: tempo, tensão, velocidade (*.csv *.txt);;Todos os arquivos (*)</translation>
    </message>
    <message>
        <source>Cannot identify the motor</source>
        <translation>Não foi possível identificar o motor</translation>
    </message>
    <message>
        <source>Left motor's gain K m</source>
        <translation>Ganho K m do motor esquerdo</translation>
    </message>
    <message>
        <source>Right motor's gain K m</source>
        <translation>Ganho K m do motor direito</translation>
    </message>
    <message>
        <source>Left motor's time constant T</source>
        <translation>Constante de tempo T do motor esquerdo</translation>
    </message>
    <message>
        <source>Right motor's time constant T</source>
        <translation>Constante de tempo T do motor direito</translation>
    </message>
    <message>
        <source>%1 Not used: the chair keeps the last valid value.</source>
        <translation>%1 Não usado: a cadeira mantém o último valor válido.</translation>
    </message>
</context>
<context>
    <name>rehab::widgets::CheckedSpinBox</name>
    <message>
        <source>%1 to %2%3</source>
        <translation>%1 a %2%3</translation>
    </message>
    <message>
        <source>%1 is empty; enter %2.</source>
        <translation>%1: campo vazio; digite um valor de %2.</translation>
    </message>
    <message>
        <source>%1: "%2" is not a number; enter %3.</source>
        <translation>%1: "%2" não é um número; digite um valor de %3.</translation>
    </message>
    <message>
        <source>%1: %2 is outside the accepted range, %3.</source>
        <translation>%1: %2 está fora da faixa aceita, de %3.</translation>
    </message>
    <message>
        <source>%1: %2 is not a whole number; enter %3.</source>
        <translation>%1: %2 não é um número inteiro; digite um valor de %3.</translation>
    </message>
    <message>
        <source>%1: %2 has more than %3 decimals.</source>
        <translation>%1: %2 tem mais de %3 casas decimais.</translation>
    </message>
    <message>
        <source>%1: %2 is below %3, %4%5.</source>
        <translation>%1: %2 está abaixo de %3, %4%5.</translation>
    </message>
    <message>
        <source>%1: %2 is above %3, %4%5.</source>
        <translation>%1: %2 está acima de %3, %4%5.</translation>
    </message>
</context>
<context>
    <name>rehab::widgets::DspPanel</name>
    <message>
        <source>drive wheel radius</source>
        <translation>raio da roda motriz</translation>
    </message>
    <message>
        <source>distance between the drive wheels</source>
        <translation>distância entre as rodas motrizes</translation>
    </message>
    <message>
        <source>gear ratio (motor turns per wheel turn)</source>
        <translation>relação de redução (voltas do motor por volta da roda)</translation>
    </message>
    <message>
        <source>left speed loop Kp</source>
        <translation>Kp da malha de velocidade esquerda</translation>
    </message>
    <message>
        <source>left speed loop Ki</source>
        <translation>Ki da malha de velocidade esquerda</translation>
    </message>
    <message>
        <source>left speed loop Kd</source>
        <translation>Kd da malha de velocidade esquerda</translation>
    </message>
    <message>
        <source>left speed loop sampling time</source>
        <translation>período de amostragem da malha de velocidade esquerda</translation>
    </message>
    <message>
        <source>right speed loop Kp</source>
        <translation>Kp da malha de velocidade direita</translation>
    </message>
    <message>
        <source>right speed loop Ki</source>
        <translation>Ki da malha de velocidade direita</translation>
    </message>
    <message>
        <source>right speed loop Kd</source>
        <translation>Kd da malha de velocidade direita</translation>
    </message>
    <message>
        <source>right speed loop sampling time</source>
        <translation>período de amostragem da malha de velocidade direita</translation>
    </message>
    <message>
        <source>top speed</source>
        <translation>velocidade máxima</translation>
    </message>
    <message>
        <source>top turn rate</source>
        <translation>velocidade de giro máxima</translation>
    </message>
    <message>
        <source>acceleration limit</source>
        <translation>limite de aceleração</translation>
    </message>
    <message>
        <source>angular acceleration limit</source>
        <translation>limite de aceleração angular</translation>
    </message>
    <message>
        <source>largest motor voltage</source>
        <translation>maior tensão no motor</translation>
    </message>
    <message>
        <source>speed after "forward"</source>
        <translation>velocidade após "frente"</translation>
    </message>
    <message>
        <source>speed after "backward"</source>
        <translation>velocidade após "ré"</translation>
    </message>
    <message>
        <source>turn rate after "left" or "right"</source>
        <translation>velocidade de giro após "esquerda" ou "direita"</translation>
    </message>
    <message>
        <source>flow sensor full scale</source>
        <translation>fundo de escala do sensor de fluxo</translation>
    </message>
    <message>
        <source>sip-and-puff threshold</source>
        <translation>limiar de sopro e sucção</translation>
    </message>
    <message>
        <source>sip-and-puff hysteresis</source>
        <translation>histerese de sopro e sucção</translation>
    </message>
    <message>
        <source>short pulse (stop)</source>
        <translation>pulso curto (parar)</translation>
    </message>
    <message>
        <source>medium pulse (forward, left)</source>
        <translation>pulso médio (frente, esquerda)</translation>
    </message>
    <message>
        <source>long pulse (backward, right)</source>
        <translation>pulso longo (ré, direita)</translation>
    </message>
    <message>
        <source>pulse duration tolerance</source>
        <translation>tolerância da duração do pulso</translation>
    </message>
    <message>
        <source>dips shorter than this belong to the pulse</source>
        <translation>quedas mais curtas que isto fazem parte do pulso</translation>
    </message>
    <message>
        <source>sensor units</source>
        <translation>unidades do sensor</translation>
    </message>
    <message>
        <source>of full scale</source>
        <translation>do fundo de escala</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Parar</translation>
    </message>
    <message>
        <source>Forward</source>
        <translation>Frente</translation>
    </message>
    <message>
        <source>Backward</source>
        <translation>Ré</translation>
    </message>
    <message>
        <source>Left</source>
        <translation>Esquerda</translation>
    </message>
    <message>
        <source>Right</source>
        <translation>Direita</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>%1 (%2, %3)</source>
        <translation>%1 (%2, %3)</translation>
    </message>
    <message>
        <source>Re&amp;fresh</source>
        <translation>A&amp;tualizar</translation>
    </message>
    <message>
        <source>Look again for serial ports (after plugging the cable in).</source>
        <translation>Procurar de novo as portas seriais (depois de conectar o cabo).</translation>
    </message>
    <message>
        <source>&amp;Connect</source>
        <translation>&amp;Conectar</translation>
    </message>
    <message>
        <source>&amp;Disconnect</source>
        <translation>&amp;Desconectar</translation>
    </message>
    <message>
        <source>Chair</source>
        <translation>Cadeira</translation>
    </message>
    <message>
        <source>&amp;Push to chair...</source>
        <translation>&amp;Enviar à cadeira...</translation>
    </message>
    <message>
        <source>Write the workbench's %1 parameters to the chair, check each value it answers, commit them to its flash and compare the hashes.</source>
        <translation>Grava os %1 parâmetros da bancada na cadeira, confere cada valor que ela responde, grava-os na sua flash e compara os hashes.</translation>
    </message>
    <message>
        <source>&amp;Read from chair</source>
        <translation>&amp;Ler da cadeira</translation>
    </message>
    <message>
        <source>Read every parameter the chair holds and show it next to the workbench's values.</source>
        <translation>Lê todos os parâmetros que a cadeira guarda e os mostra ao lado dos valores da bancada.</translation>
    </message>
    <message>
        <source>&amp;Use the chair's values</source>
        <translation>&amp;Usar os valores da cadeira</translation>
    </message>
    <message>
        <source>Replace the workbench's parameters by the values read from the chair.</source>
        <translation>Substitui os parâmetros da bancada pelos valores lidos da cadeira.</translation>
    </message>
    <message>
        <source>Parameter</source>
        <translation>Parâmetro</translation>
    </message>
    <message>
        <source>Sent</source>
        <translation>Enviado</translation>
    </message>
    <message>
        <source>Held</source>
        <translation>Guardado</translation>
    </message>
    <message>
        <source>OK</source>
        <translation>OK</translation>
    </message>
    <message>
        <source>Workbench</source>
        <translation>Bancada</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>Parâmetros</translation>
    </message>
    <message>
        <source>Start &amp;telemetry</source>
        <translation>&amp;Iniciar telemetria</translation>
    </message>
    <message>
        <source>The chair sends its wheel speeds, references, PWM duty and flow sensor %1 times a second.</source>
        <translation>A cadeira envia as velocidades das rodas, as referências, o ciclo de trabalho do PWM e o sensor de fluxo %1 vezes por segundo.</translation>
    </message>
    <message>
        <source>chair time (s)</source>
        <translation>tempo da cadeira (s)</translation>
    </message>
    <message>
        <source>left wheel (rad/s)</source>
        <translation>roda esquerda (rad/s)</translation>
    </message>
    <message>
        <source>reference</source>
        <translation>referência</translation>
    </message>
    <message>
        <source>measured</source>
        <translation>medida</translation>
    </message>
    <message>
        <source>right wheel (rad/s)</source>
        <translation>roda direita (rad/s)</translation>
    </message>
    <message>
        <source>PWM duty</source>
        <translation>ciclo de trabalho do PWM</translation>
    </message>
    <message>
        <source>left</source>
        <translation>esquerda</translation>
    </message>
    <message>
        <source>right</source>
        <translation>direita</translation>
    </message>
    <message>
        <source>flow (sensor units)</source>
        <translation>fluxo (unidades do sensor)</translation>
    </message>
    <message>
        <source>flow</source>
        <translation>fluxo</translation>
    </message>
    <message>
        <source>decoded command</source>
        <translation>comando decodificado</translation>
    </message>
    <message>
        <source>command</source>
        <translation>comando</translation>
    </message>
    <message>
        <source>&amp;Hold to puff</source>
        <translation>Segure para s&amp;oprar</translation>
    </message>
    <message>
        <source>Blows into the virtual chair's flow sensor while held: 0.5 s stop, 1 s forward, 1.5 s backward.</source>
        <translation>Sopra no sensor de fluxo da cadeira virtual enquanto segurado: 0,5 s parar, 1 s frente, 1,5 s ré.</translation>
    </message>
    <message>
        <source>Hold to &amp;sip</source>
        <translation>Segure para su&amp;gar</translation>
    </message>
    <message>
        <source>Sucks on the virtual chair's flow sensor while held: 0.5 s stop, 1 s left, 1.5 s right.</source>
        <translation>Suga o sensor de fluxo da cadeira virtual enquanto segurado: 0,5 s parar, 1 s esquerda, 1,5 s direita.</translation>
    </message>
    <message>
        <source>Virtual chair's flow sensor</source>
        <translation>Sensor de fluxo da cadeira virtual</translation>
    </message>
    <message>
        <source>Exact pulse:</source>
        <translation>Pulso exato:</translation>
    </message>
    <message>
        <source>Sends the pulse of this command, of exactly its window's duration.</source>
        <translation>Envia o pulso deste comando, com exatamente a duração da sua janela.</translation>
    </message>
    <message>
        <source>Live telemetry (last %1 s)</source>
        <translation>Telemetria ao vivo (últimos %1 s)</translation>
    </message>
    <message>
        <source>Frames exchanged (hex)</source>
        <translation>Quadros trocados (hex)</translation>
    </message>
    <message>
        <source>Not connected.</source>
        <translation>Não conectado.</translation>
    </message>
    <message>
        <source>Virtual wheelchair (no hardware needed)</source>
        <translation>Cadeira de rodas virtual (sem hardware)</translation>
    </message>
    <message>
        <source>The virtual wheelchair cannot start.</source>
        <translation>A cadeira de rodas virtual não consegue iniciar.</translation>
    </message>
    <message>
        <source>No temporary folder for its port: %1</source>
        <translation>Não há pasta temporária para a porta dele: %1</translation>
    </message>
    <message>
        <source>Stop &amp;telemetry</source>
        <translation>&amp;Parar telemetria</translation>
    </message>
    <message>
        <source>the virtual wheelchair</source>
        <translation>a cadeira de rodas virtual</translation>
    </message>
    <message>
        <source>Connecting to %1...</source>
        <translation>Conectando a %1...</translation>
    </message>
    <message>
        <source>Not connected to %1.</source>
        <translation>Não conectado a %1.</translation>
    </message>
    <message>
        <source>Connected to %1.</source>
        <translation>Conectado a %1.</translation>
    </message>
    <message>
        <source>Push the workbench's parameters, read what the chair holds, or start the telemetry.</source>
        <translation>Envie os parâmetros da bancada, leia o que a cadeira guarda ou inicie a telemetria.</translation>
    </message>
    <message>
        <source>Connected to the chair %1.</source>
        <translation>Conectado à cadeira %1.</translation>
    </message>
    <message>
        <source>Disconnected.</source>
        <translation>Desconectado.</translation>
    </message>
    <message>
        <source>Check the cable and that the chair is powered, then press Connect again.</source>
        <translation>Verifique o cabo e se a cadeira está ligada, depois pressione Conectar de novo.</translation>
    </message>
    <message>
        <source>The telemetry stopped: the link to the chair was lost.</source>
        <translation>A telemetria parou: a conexão com a cadeira foi perdida.</translation>
    </message>
    <message>
        <source>The link to the chair was lost.</source>
        <translation>A conexão com a cadeira foi perdida.</translation>
    </message>
    <message>
        <source>telemetry</source>
        <translation>telemetria</translation>
    </message>
    <message>
        <source>flash</source>
        <translation>flash</translation>
    </message>
    <message>
        <source>sip-and-puff</source>
        <translation>sopro e sucção</translation>
    </message>
    <message>
        <source>Serial number:</source>
        <translation>Número de série:</translation>
    </message>
    <message>
        <source>Firmware:</source>
        <translation>Firmware:</translation>
    </message>
    <message>
        <source>Protocol:</source>
        <translation>Protocolo:</translation>
    </message>
    <message>
        <source>%1.%2 (this workbench: %3.%4)</source>
        <translation>%1.%2 (esta bancada: %3.%4)</translation>
    </message>
    <message>
        <source>Capabilities:</source>
        <translation>Recursos:</translation>
    </message>
    <message>
        <source>none</source>
        <translation>nenhum</translation>
    </message>
    <message>
        <source>Parameters:</source>
        <translation>Parâmetros:</translation>
    </message>
    <message>
        <source>These parameters cannot be pushed.</source>
        <translation>Estes parâmetros não podem ser enviados.</translation>
    </message>
    <message>
        <source>%1 Nothing was sent.</source>
        <translation>%1 Nada foi enviado.</translation>
    </message>
    <message>
        <source>Push to the chair?</source>
        <translation>Enviar à cadeira?</translation>
    </message>
    <message>
        <source>&lt;p&gt;Write these %1 values to %2, check each answer and commit them to its flash?&lt;/p&gt;%3&lt;p&gt;The chair's previous parameters are overwritten.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Gravar estes %1 valores em %2, conferir cada resposta e gravá-los na sua flash?&lt;/p&gt;%3&lt;p&gt;Os parâmetros anteriores da cadeira são sobrescritos.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Write and commit</source>
        <translation>Gravar e confirmar</translation>
    </message>
    <message>
        <source>Push cancelled: nothing was sent.</source>
        <translation>Envio cancelado: nada foi enviado.</translation>
    </message>
    <message>
        <source>Writing %1 parameters and reading each one back...</source>
        <translation>Gravando %1 parâmetros e lendo cada um de volta...</translation>
    </message>
    <message>
        <source>Chair parameters verified.</source>
        <translation>Parâmetros da cadeira verificados.</translation>
    </message>
    <message>
        <source>Chair parameters NOT verified.</source>
        <translation>Parâmetros da cadeira NÃO verificados.</translation>
    </message>
    <message>
        <source>ok</source>
        <translation>ok</translation>
    </message>
    <message>
        <source>Committed to flash. Expected hash %1, flash hash %2%3; %4 retries.</source>
        <translation>Gravado na flash. Hash esperado %1, hash da flash %2%3; %4 retentativas.</translation>
    </message>
    <message>
        <source> (equal)</source>
        <translation> (iguais)</translation>
    </message>
    <message>
        <source> (DIFFERENT)</source>
        <translation> (DIFERENTES)</translation>
    </message>
    <message>
        <source>Not committed: the chair's flash still holds its previous set. Expected hash %1; %2 retries.</source>
        <translation>Não gravado: a flash da cadeira ainda guarda o conjunto anterior. Hash esperado %1; %2 retentativas.</translation>
    </message>
    <message>
        <source>Verified: the chair holds exactly the workbench's %1 parameters, in RAM and in flash.</source>
        <translation>Verificado: a cadeira guarda exatamente os %1 parâmetros da bancada, na RAM e na flash.</translation>
    </message>
    <message>
        <source>NOT verified: do not drive the chair with these settings.</source>
        <translation>NÃO verificado: não conduza a cadeira com estes ajustes.</translation>
    </message>
    <message>
        <source>Reading %1 parameters...</source>
        <translation>Lendo %1 parâmetros...</translation>
    </message>
    <message>
        <source>The chair's parameters could not be read.</source>
        <translation>Não foi possível ler os parâmetros da cadeira.</translation>
    </message>
    <message>
        <source>RAM hash %1, flash hash %2: the chair has changes that are not committed (lost at power-off).</source>
        <translation>Hash da RAM %1, hash da flash %2: a cadeira tem alterações não gravadas (perdidas ao desligar).</translation>
    </message>
    <message>
        <source>RAM hash %1 equals the flash hash: what the chair holds is committed.</source>
        <translation>O hash da RAM %1 é igual ao da flash: o que a cadeira guarda está gravado.</translation>
    </message>
    <message>
        <source>The chair holds exactly the workbench's parameters.</source>
        <translation>A cadeira guarda exatamente os parâmetros da bancada.</translation>
    </message>
    <message>
        <source>Parameters that differ from the chair: %1 (highlighted).</source>
        <translation>Parâmetros diferentes dos da cadeira: %1 (destacados).</translation>
    </message>
    <message>
        <source>Push to the chair to send the workbench's values, or use the chair's values here.</source>
        <translation>Envie à cadeira para gravar os valores da bancada, ou use aqui os valores da cadeira.</translation>
    </message>
    <message>
        <source>The workbench now has the values read from the chair.</source>
        <translation>A bancada agora tem os valores lidos da cadeira.</translation>
    </message>
    <message>
        <source>The telemetry could not be started: %1</source>
        <translation>Não foi possível iniciar a telemetria: %1</translation>
    </message>
    <message>
        <source>The telemetry could not be stopped: %1</source>
        <translation>Não foi possível parar a telemetria: %1</translation>
    </message>
    <message>
        <source>%1 samples/s (stated %2)</source>
        <translation>%1 amostras/s (nominal %2)</translation>
    </message>
    <message>
        <source>received %1, gaps %2, dropped %3</source>
        <translation>recebidas %1, lacunas %2, perdidas %3</translation>
    </message>
    <message>
        <source>last command: %1 (%2 decoded)</source>
        <translation>último comando: %1 (%2 decodificados)</translation>
    </message>
    <message>
        <source>last command: none</source>
        <translation>último comando: nenhum</translation>
    </message>
    <message>
        <source>No telemetry for %1 s: the chair stopped sending. Check the cable and the chair's power; stop and start the telemetry, or connect again.</source>
        <translation>Sem telemetria há %1 s: a cadeira parou de enviar. Verifique o cabo e a alimentação da cadeira; pare e inicie a telemetria, ou conecte de novo.</translation>
    </message>
    <message>
        <source>No telemetry has arrived: the chair does not send it. Check the cable and the chair's power.</source>
        <translation>Nenhuma telemetria chegou: a cadeira não a envia. Verifique o cabo e a alimentação da cadeira.</translation>
    </message>
    <message>
        <source>The chair restarted while sending (its counter went back); restarts: %1.</source>
        <translation>A cadeira reiniciou durante o envio (seu contador voltou); reinícios: %1.</translation>
    </message>
    <message>
        <source>puffing %1 s</source>
        <translation>soprando %1 s</translation>
    </message>
    <message>
        <source>sipping %1 s</source>
        <translation>sugando %1 s</translation>
    </message>
    <message>
        <source>puffing...</source>
        <translation>soprando...</translation>
    </message>
    <message>
        <source>sipping...</source>
        <translation>sugando...</translation>
    </message>
    <message>
        <source>puffed for %1 s</source>
        <translation>soprou por %1 s</translation>
    </message>
    <message>
        <source>sipped for %1 s</source>
        <translation>sugou por %1 s</translation>
    </message>
    <message>
        <source>&lt;- damaged frame: %1</source>
        <translation>&lt;- quadro danificado: %1</translation>
    </message>
    <message>
        <source>&lt;- TELEMETRY_DATA frames: %1</source>
        <translation>&lt;- quadros TELEMETRY_DATA: %1</translation>
    </message>
    <message>
        <source>Connecting to the virtual wheelchair...</source>
        <translation>Conectando à cadeira de rodas virtual...</translation>
    </message>
    <message>
        <source>Not connected to the virtual wheelchair.</source>
        <translation>Não conectado à cadeira de rodas virtual.</translation>
    </message>
    <message>
        <source>Connected to the virtual wheelchair.</source>
        <translation>Conectado à cadeira de rodas virtual.</translation>
    </message>
    <message>
        <source>The serial port of the chair's DSP, or the virtual wheelchair to try everything without hardware. Any path can be typed in: the link of a running "rehabctl devsim wheelchair", or /dev/ttyUSB0.</source>
        <translation>A porta serial do DSP da cadeira, ou a cadeira de rodas virtual para experimentar tudo sem hardware. Qualquer caminho pode ser digitado: o link de um "rehabctl devsim wheelchair" em execução, ou /dev/ttyUSB0.</translation>
    </message>
    <message>
        <source>The window was closed during the push (%1). %2</source>
        <translation>A janela foi fechada durante o envio (%1). %2</translation>
    </message>
    <message>
        <source>The audit log could not be written: %1</source>
        <translation>O registro de auditoria não pôde ser gravado: %1</translation>
    </message>
    <message>
        <source>Which port?</source>
        <translation>Qual porta?</translation>
    </message>
    <message>
        <source>Choose a port from the list or type its path.</source>
        <translation>Escolha uma porta da lista ou digite o caminho dela.</translation>
    </message>
    <message>
        <source>Verified.</source>
        <translation>Verificado.</translation>
    </message>
    <message>
        <source>%v of %m answers</source>
        <translation>%v de %m respostas</translation>
    </message>
    <message>
        <source>These parameters cannot be pushed: a field holds a wrong entry.</source>
        <translation>Estes parâmetros não podem ser enviados: um campo tem um valor inválido.</translation>
    </message>
    <message>
        <source>%1 Nothing was sent. Correct the red fields, then push again.</source>
        <translation>%1 Nada foi enviado. Corrija os campos em vermelho e envie de novo.</translation>
    </message>
    <message>
        <source>Wheels and flow</source>
        <translation>Rodas e fluxo</translation>
    </message>
    <message>
        <source>Sip-and-puff calibration (hPa)</source>
        <translation>Calibração do sopro e sucção (hPa)</translation>
    </message>
    <message>
        <source>The braking check of profile "%1" failed.</source>
        <translation>A verificação de frenagem do perfil "%1" falhou.</translation>
    </message>
    <message>
        <source>Over the braking-distance limit</source>
        <translation>Acima do limite de distância de frenagem</translation>
    </message>
    <message>
        <source>&lt;p&gt;Driving profile "%1": %2&lt;/p&gt;</source>
        <translation>&lt;p&gt;Perfil de condução "%1": %2&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Push cancelled: profile "%1" is over its braking-distance limit; nothing was sent.</source>
        <translation>Envio cancelado: o perfil "%1" está acima do seu limite de distância de frenagem; nada foi enviado.</translation>
    </message>
    <message>
        <source>Sip-and-puff thresholds set from %1 hPa (soft), %2 hPa (deadband), %3 hPa (hard; 0: none): push to send them to the chair.</source>
        <translation>Limiares de sopro e sucção definidos a partir de %1 hPa (suave), %2 hPa (zona morta), %3 hPa (forte; 0: nenhum): envie-os à cadeira.</translation>
    </message>
</context>
<context>
    <name>rehab::widgets::EenmTab</name>
    <message>
        <source>&amp;Design &amp;&amp; simulate</source>
        <translation>&amp;Projetar e simular</translation>
    </message>
    <message>
        <source>Compute the PID gains and simulate the loop now (F5). This also happens by itself after every change.</source>
        <translation>Calcula os ganhos do PID e simula a malha agora (F5). Isso também acontece sozinho após cada alteração.</translation>
    </message>
    <message>
        <source>Add to c&amp;omparison</source>
        <translation>Adicionar à c&amp;omparação</translation>
    </message>
    <message>
        <source>Keep this response on the plots to compare it with other patients or designs (up to %1).</source>
        <translation>Mantém esta resposta nos gráficos para compará-la com outros pacientes ou projetos (até %1).</translation>
    </message>
    <message>
        <source>C&amp;lear comparison</source>
        <translation>&amp;Limpar comparação</translation>
    </message>
    <message>
        <source>Remove the kept responses and the imported measurement from the plots.</source>
        <translation>Remove dos gráficos as respostas mantidas e a medição importada.</translation>
    </message>
    <message>
        <source>&amp;Reset zoom</source>
        <translation>&amp;Restaurar zoom</translation>
    </message>
    <message>
        <source>Show all the data again (Ctrl+0, or double-click a plot).</source>
        <translation>Mostra todos os dados novamente (Ctrl+0, ou clique duplo em um gráfico).</translation>
    </message>
    <message>
        <source>Gains copied to the clipboard.</source>
        <translation>Ganhos copiados para a área de transferência.</translation>
    </message>
    <message>
        <source>Response kept for comparison (%1 of %2).</source>
        <translation>Resposta mantida para comparação (%1 de %2).</translation>
    </message>
    <message>
        <source>Measured: %1</source>
        <translation>Medido: %1</translation>
    </message>
    <message>
        <source>Imported %1 measured samples from %2.</source>
        <translation>%1 amostras medidas importadas de %2.</translation>
    </message>
    <message>
        <source>There is no simulated response to export; fix the design first.</source>
        <translation>Não há resposta simulada para exportar; corrija o projeto primeiro.</translation>
    </message>
    <message>
        <source>Step response</source>
        <translation>Degrau</translation>
    </message>
    <message>
        <source>Robustness</source>
        <translation>Robustez</translation>
    </message>
    <message>
        <source>Fatigue</source>
        <translation>Fadiga</translation>
    </message>
    <message>
        <source>Patient parameters identified from %1 (NRMSE %2 %).</source>
        <translation>Parâmetros do paciente identificados a partir de %1 (NRMSE %2 %).</translation>
    </message>
    <message>
        <source>Identify from recording</source>
        <translation>Identificar a partir de um registro</translation>
    </message>
    <message>
        <source>CSV files: time, stimulus, force (*.csv *.txt);;All files (*)</source>
        <translation>Arquivos CSV: tempo, estímulo, força (*.csv *.txt);;Todos os arquivos (*)</translation>
    </message>
    <message>
        <source>Cannot identify the patient</source>
        <translation>Não foi possível identificar o paciente</translation>
    </message>
    <message>
        <source>Stimulator</source>
        <translation>Estimulador</translation>
    </message>
    <message>
        <source>Fix the fields marked in red first: the last valid design is not what the fields show.</source>
        <translation>Corrija primeiro os campos marcados em vermelho: o último projeto válido não é o que os campos mostram.</translation>
    </message>
    <message>
        <source>Not designed: these entries cannot be used.</source>
        <translation>Não projetado: estes valores não podem ser usados.</translation>
    </message>
    <message>
        <source>The gains, results and plots are still those of the last valid entries.</source>
        <translation>Os ganhos, resultados e gráficos ainda são os dos últimos valores válidos.</translation>
    </message>
    <message>
        <source>The patient cannot be saved: %1</source>
        <translation>O paciente não pode ser salvo: %1</translation>
    </message>
    <message>
        <source>No export of values that are not shown: fix the fields marked in red first.</source>
        <translation>Nenhuma exportação de valores que não estão na tela: corrija primeiro os campos marcados em vermelho.</translation>
    </message>
    <message>
        <source>No report of values that are not shown: fix the fields marked in red first.</source>
        <translation>Nenhum relatório de valores que não estão na tela: corrija primeiro os campos marcados em vermelho.</translation>
    </message>
    <message>
        <source>Frequency</source>
        <translation>Frequência</translation>
    </message>
    <message>
        <source>Timing</source>
        <translation>Atraso</translation>
    </message>
    <message>
        <source>Device</source>
        <translation>Dispositivo</translation>
    </message>
    <message>
        <source>Stimulation</source>
        <translation>Estimulação</translation>
    </message>
    <message>
        <source>No report of values that are not shown: %1</source>
        <translation>Nenhum relatório de valores que não estão na tela: %1</translation>
    </message>
</context>
<context>
    <name>rehab::widgets::FatigueView</name>
    <message>
        <source>Fatigue scenario</source>
        <translation>Cenário de fadiga</translation>
    </message>
    <message>
        <source>Exponential</source>
        <translation>Exponencial</translation>
    </message>
    <message>
        <source>Linear</source>
        <translation>Linear</translation>
    </message>
    <message>
        <source>How the muscle's gain β falls over the session.</source>
        <translation>Como o ganho β do músculo cai ao longo da sessão.</translation>
    </message>
    <message>
        <source>Profile:</source>
        <translation>Perfil:</translation>
    </message>
    <message>
        <source>β falls to this share of its value at the start.</source>
        <translation>β cai para esta parcela do seu valor inicial.</translation>
    </message>
    <message>
        <source>Final β:</source>
        <translation>β final:</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>Linear: the time at which β reaches its final value. Exponential: the time constant.</source>
        <translation>Linear: o instante em que β atinge o valor final. Exponencial: a constante de tempo.</translation>
    </message>
    <message>
        <source>Fatigue time:</source>
        <translation>Tempo de fadiga:</translation>
    </message>
    <message>
        <source>How long the simulated session lasts.</source>
        <translation>Quanto dura a sessão simulada.</translation>
    </message>
    <message>
        <source>Session:</source>
        <translation>Sessão:</translation>
    </message>
    <message>
        <source>e.g. 40:0.8, 80:1</source>
        <translation>p. ex. 40:0.8, 80:1</translation>
    </message>
    <message>
        <source>Optional setpoint changes as time:value pairs (seconds, volts); empty: hold the setpoint of the specifications.</source>
        <translation>Mudanças opcionais da referência como pares tempo:valor (segundos, volts); vazio: mantém a referência das especificações.</translation>
    </message>
    <message>
        <source>Setpoint steps:</source>
        <translation>Degraus de referência:</translation>
    </message>
    <message>
        <source>Simulating the session…</source>
        <translation>Simulando a sessão…</translation>
    </message>
    <message>
        <source>Session of %1 s simulated in %2 ms.</source>
        <translation>Sessão de %1 s simulada em %2 ms.</translation>
    </message>
    <message>
        <source>Final β</source>
        <translation>β final</translation>
    </message>
    <message>
        <source>Fatigue time</source>
        <translation>Tempo de fadiga</translation>
    </message>
    <message>
        <source>Session</source>
        <translation>Sessão</translation>
    </message>
    <message>
        <source>Recompute &amp;now</source>
        <translation>Recalcular ago&amp;ra</translation>
    </message>
    <message>
        <source>The session is simulated again by itself after every change; this runs it again at once.</source>
        <translation>A sessão é simulada de novo sozinha após cada mudança; isto a simula de novo imediatamente.</translation>
    </message>
    <message>
        <source>The session is simulated when this view is shown, and again after every change.</source>
        <translation>A sessão é simulada quando esta vista é mostrada, e de novo após cada mudança.</translation>
    </message>
    <message>
        <source>The patient or the design changed since this run: it is simulated again when this view is shown. The report leaves an out-of-date run out.</source>
        <translation>O paciente ou o projeto mudou desde esta simulação: ela é refeita quando esta vista for mostrada. O relatório omite uma simulação desatualizada.</translation>
    </message>
    <message>
        <source>Not computed: %1 Correct the red fields.</source>
        <translation>Não calculado: %1 Corrija os campos em vermelho.</translation>
    </message>
</context>
<context>
    <name>rehab::widgets::FloorPlanView</name>
    <message>
        <source>The floor seen from above: x forward, y to the chair's left, heading counterclockwise. A positive W turns the chair to the right.</source>
        <translation>O piso visto de cima: x para a frente, y para a esquerda da cadeira, orientação no sentido anti-horário. Um W positivo gira a cadeira para a direita.</translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <source>x forward, y left, heading counterclockwise; grid 1 m</source>
        <translation>x para a frente, y para a esquerda, orientação anti-horária; grade de 1 m</translation>
    </message>
    <message>
        <source>start</source>
        <translation>início</translation>
    </message>
    <message>
        <source>end</source>
        <translation>fim</translation>
    </message>
</context>
<context>
    <name>rehab::widgets::FrequencyView</name>
    <message>
        <source>No design yet.</source>
        <translation>Ainda sem projeto.</translation>
    </message>
    <message>
        <source>Do not use these gains.</source>
        <translation>Não use estes ganhos.</translation>
    </message>
    <message>
        <source>Every margin meets the usual rules (gain margin ≥ %1 dB, phase margin ≥ %2°, Ms ≤ %3).</source>
        <translation>Todas as margens atendem às regras usuais (margem de ganho ≥ %1 dB, margem de fase ≥ %2°, Ms ≤ %3).</translation>
    </message>
    <message>
        <source>Margin rules broken: %1. The numbers in red say which.</source>
        <translation>Regras de margem violadas: %1. Os números em vermelho dizem quais.</translation>
    </message>
</context>
<context>
    <name>rehab::widgets::IdentifyDialog</name>
    <message>
        <source>Identify the patient from a recording</source>
        <translation>Identificar o paciente a partir de um registro</translation>
    </message>
    <message>
        <source>&amp;Apply to the patient</source>
        <translation>&amp;Aplicar ao paciente</translation>
    </message>
    <message>
        <source>Replace β, ξ and ωn of the patient with the fitted values; the name, ID and notes stay.</source>
        <translation>Substitui β, ξ e ωn do paciente pelos valores ajustados; nome, ID e observações permanecem.</translation>
    </message>
    <message>
        <source>&amp;Keep the patient as is</source>
        <translation>&amp;Manter o paciente como está</translation>
    </message>
    <message>
        <source>Time [s]</source>
        <translation>Tempo [s]</translation>
    </message>
    <message>
        <source>Force / stimulus</source>
        <translation>Força / estímulo</translation>
    </message>
    <message>
        <source>Stimulus</source>
        <translation>Estímulo</translation>
    </message>
    <message>
        <source>Recorded force: %1</source>
        <translation>Força registrada: %1</translation>
    </message>
    <message>
        <source>Residual</source>
        <translation>Resíduo</translation>
    </message>
    <message>
        <source>This recording cannot support a fit: %1</source>
        <translation>Este registro não permite um ajuste: %1</translation>
    </message>
    <message>
        <source>The recording %1 cannot support a fit: %2</source>
        <translation>O registro %1 não permite um ajuste: %2</translation>
    </message>
    <message>
        <source>Fitted model (NRMSE %1 %)</source>
        <translation>Modelo ajustado (NRMSE %1 %)</translation>
    </message>
    <message>
        <source>Residual force − model</source>
        <translation>Resíduo força − modelo</translation>
    </message>
    <message>
        <source>good fit</source>
        <translation>bom ajuste</translation>
    </message>
    <message>
        <source>usable fit, check the plot</source>
        <translation>ajuste utilizável, confira o gráfico</translation>
    </message>
    <message>
        <source>poor fit: the model does not explain this recording</source>
        <translation>ajuste ruim: o modelo não explica este registro</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt;, %2 samples.&lt;br&gt;Fitted: β = &lt;b&gt;%3&lt;/b&gt; N·s, ξ = &lt;b&gt;%4&lt;/b&gt;, ωn = &lt;b&gt;%5&lt;/b&gt; rad/s (now β = %6, ξ = %7, ωn = %8).&lt;br&gt;NRMSE = &lt;b&gt;%9 %&lt;/b&gt; (%10), %11 iterations.</source>
        <translation>&lt;b&gt;%1&lt;/b&gt;, %2 amostras.&lt;br&gt;Ajustado: β = &lt;b&gt;%3&lt;/b&gt; N·s, ξ = &lt;b&gt;%4&lt;/b&gt;, ωn = &lt;b&gt;%5&lt;/b&gt; rad/s (atual β = %6, ξ = %7, ωn = %8).&lt;br&gt;NRMSE = &lt;b&gt;%9 %&lt;/b&gt; (%10), %11 iterações.</translation>
    </message>
</context>
<context>
    <name>rehab::widgets::MainWindow</name>
    <message>
        <source>Patient files (*.json);;All files (*)</source>
        <translation>Arquivos de paciente (*.json);;Todos os arquivos (*)</translation>
    </message>
    <message>
        <source>EENM-PID</source>
        <translation>EENM-PID</translation>
    </message>
    <message>
        <source>Design the digital PID of the neuromuscular electrical stimulator.</source>
        <translation>Projete o PID digital do estimulador elétrico neuromuscular.</translation>
    </message>
    <message>
        <source>Designed and simulated in %1 ms</source>
        <translation>Projetado e simulado em %1 ms</translation>
    </message>
    <message>
        <source>Cannot design: see the results</source>
        <translation>Não foi possível projetar: veja os resultados</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Arquivo</translation>
    </message>
    <message>
        <source>&amp;New patient</source>
        <translation>&amp;Novo paciente</translation>
    </message>
    <message>
        <source>Start a new patient with the average muscle parameters.</source>
        <translation>Começa um novo paciente com os parâmetros musculares médios.</translation>
    </message>
    <message>
        <source>&amp;Open patient…</source>
        <translation>&amp;Abrir paciente…</translation>
    </message>
    <message>
        <source>Open a patient file.</source>
        <translation>Abre um arquivo de paciente.</translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation>Abrir &amp;recente</translation>
    </message>
    <message>
        <source>&amp;Save patient</source>
        <translation>&amp;Salvar paciente</translation>
    </message>
    <message>
        <source>Save the patient to its file.</source>
        <translation>Salva o paciente no seu arquivo.</translation>
    </message>
    <message>
        <source>Save patient &amp;as…</source>
        <translation>Salvar paciente &amp;como…</translation>
    </message>
    <message>
        <source>Save the patient to a new file.</source>
        <translation>Salva o paciente em um novo arquivo.</translation>
    </message>
    <message>
        <source>&amp;Import measured response (CSV)…</source>
        <translation>&amp;Importar resposta medida (CSV)…</translation>
    </message>
    <message>
        <source>Ctrl+I</source>
        <translation>Ctrl+I</translation>
    </message>
    <message>
        <source>Overlay a measured force recording (columns t and y) on the plot.</source>
        <translation>Sobrepõe ao gráfico um registro de força medido (colunas t e y).</translation>
    </message>
    <message>
        <source>Export &amp;data (CSV)…</source>
        <translation>Exportar &amp;dados (CSV)…</translation>
    </message>
    <message>
        <source>Ctrl+E</source>
        <translation>Ctrl+E</translation>
    </message>
    <message>
        <source>Save the simulated t, r, y, u, u applied and e as CSV.</source>
        <translation>Salva t, r, y, u, u aplicado e e simulados em CSV.</translation>
    </message>
    <message>
        <source>Export &amp;plot…</source>
        <translation>Exportar &amp;gráfico…</translation>
    </message>
    <message>
        <source>Ctrl+Shift+E</source>
        <translation>Ctrl+Shift+E</translation>
    </message>
    <message>
        <source>Save the force plot as PNG, SVG or PDF.</source>
        <translation>Salva o gráfico de força em PNG, SVG ou PDF.</translation>
    </message>
    <message>
        <source>Export &amp;report (PDF)…</source>
        <translation>Exportar &amp;relatório (PDF)…</translation>
    </message>
    <message>
        <source>Write the PDF report for the patient's record.</source>
        <translation>Gera o relatório em PDF para o prontuário do paciente.</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>Sa&amp;ir</translation>
    </message>
    <message>
        <source>Close the workbench.</source>
        <translation>Fecha a bancada.</translation>
    </message>
    <message>
        <source>&amp;Design</source>
        <translation>&amp;Projeto</translation>
    </message>
    <message>
        <source>&amp;Design &amp;&amp; simulate</source>
        <translation>&amp;Projetar e simular</translation>
    </message>
    <message>
        <source>Compute the gains and simulate now.</source>
        <translation>Calcula os ganhos e simula agora.</translation>
    </message>
    <message>
        <source>&amp;Copy gains</source>
        <translation>&amp;Copiar ganhos</translation>
    </message>
    <message>
        <source>Ctrl+Shift+C</source>
        <translation>Ctrl+Shift+C</translation>
    </message>
    <message>
        <source>Copy Kp, Ki, Kd, Ti, Td and Ts in the firmware's format.</source>
        <translation>Copia Kp, Ki, Kd, Ti, Td e Ts no formato do firmware.</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Exibir</translation>
    </message>
    <message>
        <source>&amp;Reset zoom</source>
        <translation>&amp;Restaurar zoom</translation>
    </message>
    <message>
        <source>Ctrl+0</source>
        <translation>Ctrl+0</translation>
    </message>
    <message>
        <source>Show all the data on the plots.</source>
        <translation>Mostra todos os dados nos gráficos.</translation>
    </message>
    <message>
        <source>&amp;Add to comparison</source>
        <translation>&amp;Adicionar à comparação</translation>
    </message>
    <message>
        <source>Ctrl+K</source>
        <translation>Ctrl+K</translation>
    </message>
    <message>
        <source>Keep the current response on the plots for comparison.</source>
        <translation>Mantém a resposta atual nos gráficos para comparação.</translation>
    </message>
    <message>
        <source>C&amp;lear comparison</source>
        <translation>&amp;Limpar comparação</translation>
    </message>
    <message>
        <source>Ctrl+Shift+K</source>
        <translation>Ctrl+Shift+K</translation>
    </message>
    <message>
        <source>Remove the kept and measured responses from the plots.</source>
        <translation>Remove dos gráficos as respostas mantidas e medidas.</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Idioma</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>Aj&amp;uda</translation>
    </message>
    <message>
        <source>&amp;About Rehab Control Workbench</source>
        <translation>&amp;Sobre o Rehab Control Workbench</translation>
    </message>
    <message>
        <source>Version and licence.</source>
        <translation>Versão e licença.</translation>
    </message>
    <message>
        <source>Untitled patient</source>
        <translation>Paciente sem título</translation>
    </message>
    <message>
        <source>%1[*] — Rehab Control Workbench</source>
        <translation>%1[*] — Rehab Control Workbench</translation>
    </message>
    <message>
        <source>Cannot open the patient file</source>
        <translation>Não foi possível abrir o arquivo do paciente</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>%1 aberto</translation>
    </message>
    <message>
        <source>Cannot save the patient file</source>
        <translation>Não foi possível salvar o arquivo do paciente</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 salvo</translation>
    </message>
    <message>
        <source>Save patient</source>
        <translation>Salvar paciente</translation>
    </message>
    <message>
        <source>Open patient</source>
        <translation>Abrir paciente</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>Alterações não salvas</translation>
    </message>
    <message>
        <source>The patient has changes that are not saved. Save them before going on?</source>
        <translation>O paciente tem alterações que não foram salvas. Salvá-las antes de continuar?</translation>
    </message>
    <message>
        <source>Export report</source>
        <translation>Exportar relatório</translation>
    </message>
    <message>
        <source>PDF files (*.pdf)</source>
        <translation>Arquivos PDF (*.pdf)</translation>
    </message>
    <message>
        <source>Cannot export the report</source>
        <translation>Não foi possível exportar o relatório</translation>
    </message>
    <message>
        <source>Report written to %1</source>
        <translation>Relatório gravado em %1</translation>
    </message>
    <message>
        <source>Export plot</source>
        <translation>Exportar gráfico</translation>
    </message>
    <message>
        <source>PNG image (*.png);;SVG drawing (*.svg);;PDF (*.pdf)</source>
        <translation>Imagem PNG (*.png);;Desenho SVG (*.svg);;PDF (*.pdf)</translation>
    </message>
    <message>
        <source>Cannot export the plot</source>
        <translation>Não foi possível exportar o gráfico</translation>
    </message>
    <message>
        <source>Plot written to %1</source>
        <translation>Gráfico gravado em %1</translation>
    </message>
    <message>
        <source>Export data</source>
        <translation>Exportar dados</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>Arquivos CSV (*.csv)</translation>
    </message>
    <message>
        <source>Cannot export the data</source>
        <translation>Não foi possível exportar os dados</translation>
    </message>
    <message>
        <source>Data written to %1</source>
        <translation>Dados gravados em %1</translation>
    </message>
    <message>
        <source>Import measured response</source>
        <translation>Importar resposta medida</translation>
    </message>
    <message>
        <source>CSV files (*.csv *.txt);;All files (*)</source>
        <translation>Arquivos CSV (*.csv *.txt);;Todos os arquivos (*)</translation>
    </message>
    <message>
        <source>Cannot import the measurement</source>
        <translation>Não foi possível importar a medição</translation>
    </message>
    <message>
        <source>About Rehab Control Workbench</source>
        <translation>Sobre o Rehab Control Workbench</translation>
    </message>
    <message>
        <source>&lt;b&gt;Rehab Control Workbench %1&lt;/b&gt;&lt;p&gt;Design, simulation and configuration of the digital PID of a neuromuscular electrical stimulator (EENM).&lt;/p&gt;&lt;p&gt;GPL-3.0-or-later. Plots by QCustomPlot.&lt;/p&gt;</source>
        <translation>&lt;b&gt;Rehab Control Workbench %1&lt;/b&gt;&lt;p&gt;Projeto, simulação e configuração do PID digital de um estimulador elétrico neuromuscular (EENM).&lt;/p&gt;&lt;p&gt;GPL-3.0-ou-posterior. Gráficos por QCustomPlot.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>I&amp;dentify from recording…</source>
        <translation>I&amp;dentificar a partir de um registro…</translation>
    </message>
    <message>
        <source>Fit the patient's β, ξ and ωn to a recorded stimulation step (CSV: time, stimulus, force).</source>
        <translation>Ajusta β, ξ e ωn do paciente a um degrau de estimulação registrado (CSV: tempo, estímulo, força).</translation>
    </message>
    <message>
        <source>Wheelchair</source>
        <translation>Cadeira de rodas</translation>
    </message>
    <message>
        <source>Tune the speed loops, the sip-and-puff decoder and the DSP of the wheelchair.</source>
        <translation>Ajuste as malhas de velocidade, o decodificador sopro-e-sucção e o DSP da cadeira de rodas.</translation>
    </message>
    <message>
        <source>Chair files (*.chair.json *.json);;All files (*)</source>
        <translation>Arquivos de cadeira (*.chair.json *.json);;Todos os arquivos (*)</translation>
    </message>
    <message>
        <source>New &amp;chair</source>
        <translation>Nova cad&amp;eira</translation>
    </message>
    <message>
        <source>Start a new chair with the paper's motors and the default limits.</source>
        <translation>Começa uma nova cadeira com os motores do artigo e os limites padrão.</translation>
    </message>
    <message>
        <source>Open c&amp;hair…</source>
        <translation>A&amp;brir cadeira…</translation>
    </message>
    <message>
        <source>Open a chair configuration file.</source>
        <translation>Abre um arquivo de configuração da cadeira.</translation>
    </message>
    <message>
        <source>Open recent c&amp;hair</source>
        <translation>Abrir cadeira recen&amp;te</translation>
    </message>
    <message>
        <source>Save cha&amp;ir</source>
        <translation>Sal&amp;var cadeira</translation>
    </message>
    <message>
        <source>Save the chair to its file.</source>
        <translation>Salva a cadeira no seu arquivo.</translation>
    </message>
    <message>
        <source>Save chair as…</source>
        <translation>Salvar cadeira como…</translation>
    </message>
    <message>
        <source>Save the chair to a new file.</source>
        <translation>Salva a cadeira em um novo arquivo.</translation>
    </message>
    <message>
        <source>Export &amp;chair report (PDF)…</source>
        <translation>Exportar relatório da &amp;cadeira (PDF)…</translation>
    </message>
    <message>
        <source>Write the PDF report of the wheelchair tab's chair: motors, speed loops, decoder and DSP parameter set.</source>
        <translation>Gerar o relatório em PDF da cadeira da aba Cadeira de rodas: motores, malhas de velocidade, decodificador e conjunto de parâmetros do DSP.</translation>
    </message>
    <message>
        <source>Untitled chair</source>
        <translation>Cadeira sem título</translation>
    </message>
    <message>
        <source>Cannot open the chair file</source>
        <translation>Não foi possível abrir o arquivo da cadeira</translation>
    </message>
    <message>
        <source>Opened the chair %1</source>
        <translation>Cadeira %1 aberta</translation>
    </message>
    <message>
        <source>Cannot save the chair file</source>
        <translation>Não foi possível salvar o arquivo da cadeira</translation>
    </message>
    <message>
        <source>Saved the chair %1</source>
        <translation>Cadeira %1 salva</translation>
    </message>
    <message>
        <source>Open chair</source>
        <translation>Abrir cadeira</translation>
    </message>
    <message>
        <source>Save chair</source>
        <translation>Salvar cadeira</translation>
    </message>
    <message>
        <source>Unsaved chair</source>
        <translation>Cadeira não salva</translation>
    </message>
    <message>
        <source>The chair has changes that are not saved. Save them before going on?</source>
        <translation>A cadeira tem alterações que não foram salvas. Salvá-las antes de continuar?</translation>
    </message>
    <message>
        <source>Export chair report</source>
        <translation>Exportar relatório da cadeira</translation>
    </message>
    <message>
        <source>Cannot export the chair report</source>
        <translation>Não é possível exportar o relatório da cadeira</translation>
    </message>
    <message>
        <source>Chair report written to %1</source>
        <translation>Relatório da cadeira gravado em %1</translation>
    </message>
    <message>
        <source>Opened %1: an older patient file with the patient only; the specifications and the simulation are the defaults. Check them, then save to keep them with the patient.</source>
        <translation>Aberto %1: um arquivo de paciente antigo, só com o paciente; as especificações e a simulação são as padrão. Confira-as e salve para guardá-las com o paciente.</translation>
    </message>
    <message>
        <source>the patient %1 (%2), changed and not saved</source>
        <translation>o paciente %1 (%2), alterado e não salvo</translation>
    </message>
    <message>
        <source>the chair %1, changed and not saved</source>
        <translation>a cadeira %1, alterada e não salva</translation>
    </message>
    <message>
        <source>Restore the unsaved work?</source>
        <translation>Restaurar o trabalho não salvo?</translation>
    </message>
    <message>
        <source>&lt;p&gt;Rehab Control Workbench did not close properly. A copy of the work that was not saved was kept at %1:&lt;/p&gt;&lt;ul&gt;%2&lt;/ul&gt;&lt;p&gt;Restore it? It is not written to its files until you save it.&lt;/p&gt;</source>
        <translation>&lt;p&gt;O Rehab Control Workbench não foi fechado corretamente. Uma cópia do trabalho não salvo foi guardada em %1:&lt;/p&gt;&lt;ul&gt;%2&lt;/ul&gt;&lt;p&gt;Restaurá-la? Ela não é gravada nos arquivos até que você a salve.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&amp;Restore</source>
        <translation>&amp;Restaurar</translation>
    </message>
    <message>
        <source>The unsaved work was restored: save the patient and the chair to keep it.</source>
        <translation>O trabalho não salvo foi restaurado: salve o paciente e a cadeira para mantê-lo.</translation>
    </message>
    <message>
        <source>Cannot restore the unsaved work</source>
        <translation>Não foi possível restaurar o trabalho não salvo</translation>
    </message>
</context>
<context>
    <name>rehab::widgets::MotionView</name>
    <message>
        <source>Forward</source>
        <translation>Frente</translation>
    </message>
    <message>
        <source>Backward</source>
        <translation>Ré</translation>
    </message>
    <message>
        <source>The linear command of the left plot: forward at the cruise speed or backward at the reverse speed, from rest at t = 0.</source>
        <translation>O comando linear do gráfico da esquerda: para frente na velocidade de cruzeiro ou para trás na velocidade de ré, a partir do repouso em t = 0.</translation>
    </message>
    <message>
        <source>Left</source>
        <translation>Esquerda</translation>
    </message>
    <message>
        <source>Right</source>
        <translation>Direita</translation>
    </message>
    <message>
        <source>The turn of the right plot, on the spot at the turn rate, from rest at t = 0. W &gt; 0 turns right (the paper's eq. 4), so a left turn has W &lt; 0.</source>
        <translation>A curva do gráfico da direita, no próprio lugar, na velocidade de giro, a partir do repouso em t = 0. W &gt; 0 vira à direita (eq. 4 do artigo), então uma curva à esquerda tem W &lt; 0.</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>How long each response is simulated.</source>
        <translation>Por quanto tempo cada resposta é simulada.</translation>
    </message>
    <message>
        <source>&amp;Wheel speeds</source>
        <translation>&amp;Velocidades das rodas</translation>
    </message>
    <message>
        <source>Also plot the left and right wheel speeds [rad/s at the wheel] under each response.</source>
        <translation>Mostrar também as velocidades das rodas esquerda e direita [rad/s na roda] abaixo de cada resposta.</translation>
    </message>
    <message>
        <source>&amp;Import measured…</source>
        <translation>&amp;Importar medição…</translation>
    </message>
    <message>
        <source>Overlay a recorded run (CSV with a header row: t [s] and v [m/s], w [rad/s] or the wheel speeds wl, wr [rad/s]) on the plot of its motion and compare it with the simulation.</source>
        <translation>Sobrepor um percurso gravado (CSV com linha de cabeçalho: t [s] e v [m/s], w [rad/s] ou as velocidades das rodas wl, wr [rad/s]) ao gráfico do seu movimento e compará-lo com a simulação.</translation>
    </message>
    <message>
        <source>&amp;Clear measured</source>
        <translation>&amp;Limpar medição</translation>
    </message>
    <message>
        <source>Remove the imported recording from the plots.</source>
        <translation>Remover dos gráficos a gravação importada.</translation>
    </message>
    <message>
        <source>E&amp;xport CSV…</source>
        <translation>E&amp;xportar CSV…</translation>
    </message>
    <message>
        <source>Save both simulated responses (references, V, W, wheel speeds, voltages) as CSV.</source>
        <translation>Salvar as duas respostas simuladas (referências, V, W, velocidades das rodas, tensões) em CSV.</translation>
    </message>
    <message>
        <source>&amp;Linear:</source>
        <translation>&amp;Linear:</translation>
    </message>
    <message>
        <source>&amp;Turn:</source>
        <translation>&amp;Curva:</translation>
    </message>
    <message>
        <source>&amp;Duration:</source>
        <translation>&amp;Duração:</translation>
    </message>
    <message>
        <source>Each response starts from rest at t = 0 and runs through the chair's two speed loops. Sign convention: V &gt; 0 drives forward; W &gt; 0 turns right (the paper's eq. 4).</source>
        <translation>Cada resposta parte do repouso em t = 0 e passa pelas duas malhas de velocidade da cadeira. Convenção de sinais: V &gt; 0 anda para frente; W &gt; 0 vira à direita (eq. 4 do artigo).</translation>
    </message>
    <message>
        <source>W &gt; 0 turns right (the paper's eq. 4).</source>
        <translation>W &gt; 0 vira à direita (eq. 4 do artigo).</translation>
    </message>
    <message>
        <source>&lt;b&gt;Linear motion&lt;/b&gt; V(t) (the paper's figure 12)</source>
        <translation>&lt;b&gt;Movimento linear&lt;/b&gt; V(t) (figura 12 do artigo)</translation>
    </message>
    <message>
        <source>&lt;b&gt;Angular motion&lt;/b&gt; W(t) (the paper's figure 13)</source>
        <translation>&lt;b&gt;Movimento angular&lt;/b&gt; W(t) (figura 13 do artigo)</translation>
    </message>
    <message>
        <source>Command</source>
        <translation>Comando</translation>
    </message>
    <message>
        <source>Rise time (10–90 %)</source>
        <translation>Tempo de subida (10–90 %)</translation>
    </message>
    <message>
        <source>Settling time (±2 %)</source>
        <translation>Tempo de estabelecimento (±2 %)</translation>
    </message>
    <message>
        <source>Overshoot</source>
        <translation>Sobressinal</translation>
    </message>
    <message>
        <source>Final error (target − final)</source>
        <translation>Erro final (alvo − final)</translation>
    </message>
    <message>
        <source>Cross-motion peak</source>
        <translation>Pico do movimento cruzado</translation>
    </message>
    <message>
        <source>Time at the PWM limit (left, right)</source>
        <translation>Tempo no limite do PWM (esquerda, direita)</translation>
    </message>
    <message>
        <source>Metrics of V against its target for the linear command and of W against its target for the turn. The cross-motion peak is the largest |W| while driving straight and the largest |V| while turning: both should stay near 0.</source>
        <translation>Métricas de V em relação ao seu alvo no comando linear e de W em relação ao seu alvo na curva. O pico do movimento cruzado é o maior |W| andando em linha reta e o maior |V| durante a curva: ambos devem ficar perto de 0.</translation>
    </message>
    <message>
        <source>Measured against simulated</source>
        <translation>Medido versus simulado</translation>
    </message>
    <message>
        <source>No recording imported. Use “Import measured…” (e.g. resources/examples/chair_forward_measured.csv).</source>
        <translation>Nenhuma gravação importada. Use “Importar medição…” (por exemplo resources/examples/chair_forward_measured.csv).</translation>
    </message>
    <message>
        <source>RMS error</source>
        <translation>Erro RMS</translation>
    </message>
    <message>
        <source>NRMSE</source>
        <translation>NRMSE</translation>
    </message>
    <message>
        <source>Largest deviation</source>
        <translation>Maior desvio</translation>
    </message>
    <message>
        <source>V [m/s]</source>
        <translation>V [m/s]</translation>
    </message>
    <message>
        <source>W [rad/s]</source>
        <translation>W [rad/s]</translation>
    </message>
    <message>
        <source>Over the span both cover, with the simulation interpolated at the measured times. NRMSE = 100 ‖measured − simulated‖ / ‖measured − its mean‖; it is not given for the motion that should stay at 0.</source>
        <translation>No intervalo coberto pelas duas, com a simulação interpolada nos instantes medidos. NRMSE = 100 ‖medido − simulado‖ / ‖medido − sua média‖; não é dado para o movimento que deveria ficar em 0.</translation>
    </message>
    <message>
        <source>Measured: %1</source>
        <translation>Medido: %1</translation>
    </message>
    <message>
        <source>Time [s]</source>
        <translation>Tempo [s]</translation>
    </message>
    <message>
        <source>Angular speed W [rad/s] (&gt; 0: right)</source>
        <translation>Velocidade angular W [rad/s] (&gt; 0: direita)</translation>
    </message>
    <message>
        <source>Linear speed V [m/s]</source>
        <translation>Velocidade linear V [m/s]</translation>
    </message>
    <message>
        <source>Target W = %1 rad/s</source>
        <translation>Alvo W = %1 rad/s</translation>
    </message>
    <message>
        <source>Target V = %1 m/s</source>
        <translation>Alvo V = %1 m/s</translation>
    </message>
    <message>
        <source>W reference (ramped)</source>
        <translation>Referência de W (em rampa)</translation>
    </message>
    <message>
        <source>V reference (ramped)</source>
        <translation>Referência de V (em rampa)</translation>
    </message>
    <message>
        <source>W(t) simulated</source>
        <translation>W(t) simulado</translation>
    </message>
    <message>
        <source>V(t) simulated</source>
        <translation>V(t) simulado</translation>
    </message>
    <message>
        <source>Settled %1 s</source>
        <translation>Estabelecido em %1 s</translation>
    </message>
    <message>
        <source>Peak (%1 % overshoot)</source>
        <translation>Pico (%1 % de sobressinal)</translation>
    </message>
    <message>
        <source>Wheel speed [rad/s]</source>
        <translation>Velocidade da roda [rad/s]</translation>
    </message>
    <message>
        <source>Left, measured</source>
        <translation>Esquerda, medida</translation>
    </message>
    <message>
        <source>Right, measured</source>
        <translation>Direita, medida</translation>
    </message>
    <message>
        <source>Left wheel</source>
        <translation>Roda esquerda</translation>
    </message>
    <message>
        <source>Right wheel</source>
        <translation>Roda direita</translation>
    </message>
    <message>
        <source>m/s</source>
        <translation>m/s</translation>
    </message>
    <message>
        <source>rad/s</source>
        <translation>rad/s</translation>
    </message>
    <message>
        <source>target %1</source>
        <translation>alvo %1</translation>
    </message>
    <message>
        <source>s</source>
        <translation>s</translation>
    </message>
    <message>
        <source>not settled within %1 s</source>
        <translation>não acomodou em %1 s</translation>
    </message>
    <message>
        <source>%</source>
        <translation>%</translation>
    </message>
    <message>
        <source>%1, %2</source>
        <translation>%1, %2</translation>
    </message>
    <message>
        <source>%1 cannot be used with this chair: %2</source>
        <translation>%1 não pode ser usado com esta cadeira: %2</translation>
    </message>
    <message>
        <source>angular</source>
        <translation>angular</translation>
    </message>
    <message>
        <source>linear</source>
        <translation>linear</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt;: %2 samples, %3 .. %4 s, the answer to “%5”; drawn on the %6 motion plot.</source>
        <translation>&lt;b&gt;%1&lt;/b&gt;: %2 amostras, %3 .. %4 s, a resposta a “%5”; desenhada no gráfico do movimento %6.</translation>
    </message>
    <message>
        <source>V and W from the wheel speeds (forward kinematics with this chair's R and D).</source>
        <translation>V e W calculados das velocidades das rodas (cinemática direta com R e D desta cadeira).</translation>
    </message>
    <message>
        <source>The plot shows another command than the recording: choose “%1” to compare like with like.</source>
        <translation>O gráfico mostra um comando diferente do da gravação: escolha “%1” para comparar os mesmos movimentos.</translation>
    </message>
    <message>
        <source>Compared over %1 .. %2 s.</source>
        <translation>Comparado de %1 a %2 s.</translation>
    </message>
    <message>
        <source>not in the recording</source>
        <translation>não está na gravação</translation>
    </message>
    <message>
        <source>— (should stay at 0)</source>
        <translation>— (deveria ficar em 0)</translation>
    </message>
    <message>
        <source>%1 at %2 s</source>
        <translation>%1 em %2 s</translation>
    </message>
    <message>
        <source>%1 cannot be read: %2</source>
        <translation>%1 não pode ser lido: %2</translation>
    </message>
    <message>
        <source>%1 is not a usable motion recording: %2</source>
        <translation>%1 não é uma gravação de movimento utilizável: %2</translation>
    </message>
    <message>
        <source>Imported %1 samples from %2: NRMSE %3 % against the simulated “%4”.</source>
        <translation>%1 amostras importadas de %2: NRMSE %3 % em relação a “%4” simulado.</translation>
    </message>
    <message>
        <source>Imported %1 samples from %2.</source>
        <translation>%1 amostras importadas de %2.</translation>
    </message>
    <message>
        <source>Import a measured motion</source>
        <translation>Importar um movimento medido</translation>
    </message>
    <message>
        <source>Motion recordings: t and v, w or wl, wr (*.csv *.txt);;All files (*)</source>
        <translation>Gravações de movimento: t e v, w ou wl, wr (*.csv *.txt);;Todos os arquivos (*)</translation>
    </message>
    <message>
        <source>Cannot import the recording</source>
        <translation>Não foi possível importar a gravação</translation>
    </message>
    <message>
        <source>Export the simulated motion</source>
        <translation>Exportar o movimento simulado</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>Arquivos CSV (*.csv)</translation>
    </message>
    <message>
        <source>Cannot export</source>
        <translation>Não foi possível exportar</translation>
    </message>
    <message>
        <source>Simulated motion responses saved to %1.</source>
        <translation>Respostas de movimento simuladas salvas em %1.</translation>
    </message>
    <message>
        <source>Linear motion</source>
        <translation>Movimento linear</translation>
    </message>
    <message>
        <source>Angular motion</source>
        <translation>Movimento angular</translation>
    </message>
    <message>
        <source>Duration</source>
        <translation>Duração</translation>
    </message>
    <message>
        <source>%1 Not used: the responses are simulated for the last valid duration.</source>
        <translation>%1 Não usado: as respostas são simuladas com a última duração válida.</translation>
    </message>
    <message>
        <source>|W| %1</source>
        <translation>|W| %1</translation>
    </message>
    <message>
        <source>|V| %1</source>
        <translation>|V| %1</translation>
    </message>
    <message>
        <source>Nothing was exported: %1</source>
        <translation>Nada foi exportado: %1</translation>
    </message>
    <message>
        <source>From the cruise speed forward and the reverse speed backward, “stop” at the chair's ramp on the V reference, both speed loops and motors simulated: the path from the command to standstill (both wheels below 1 mm/s).</source>
        <translation>A partir da velocidade de cruzeiro para frente e da velocidade de ré para trás, “parar” com a rampa da cadeira na referência de V, as duas malhas de velocidade e os motores simulados: o percurso do comando até a parada (as duas rodas abaixo de 1 mm/s).</translation>
    </message>
    <message>
        <source>&lt;b&gt;Stopping distance&lt;/b&gt; after “stop” at %1: %2 in %3 from %4 forward, %5 in %6 from %7 in reverse.</source>
        <translation>&lt;b&gt;Distância de parada&lt;/b&gt; após “parar” a %1: %2 em %3 a partir de %4 para frente, %5 em %6 a partir de %7 em ré.</translation>
    </message>
    <message>
        <source>m/s²</source>
        <translation>m/s²</translation>
    </message>
    <message>
        <source>m</source>
        <translation>m</translation>
    </message>
</context>
<context>
    <name>rehab::widgets::MotorIdentifyDialog</name>
    <message>
        <source>Identify the left motor from a recording</source>
        <translation>Identificar o motor esquerdo a partir de uma gravação</translation>
    </message>
    <message>
        <source>Identify the right motor from a recording</source>
        <translation>Identificar o motor direito a partir de uma gravação</translation>
    </message>
    <message>
        <source>&amp;Apply to the left motor</source>
        <translation>&amp;Aplicar ao motor esquerdo</translation>
    </message>
    <message>
        <source>&amp;Apply to the right motor</source>
        <translation>&amp;Aplicar ao motor direito</translation>
    </message>
    <message>
        <source>Replace the motor's gain K m and time constant T with the fitted values; the speed-loop gains stay as they are.</source>
        <translation>Substitui o ganho K m e a constante de tempo T do motor pelos valores ajustados; os ganhos da malha de velocidade ficam como estão.</translation>
    </message>
    <message>
        <source>&amp;Keep the motor as is</source>
        <translation>&amp;Manter o motor como está</translation>
    </message>
    <message>
        <source>Cannot read the recording %1: %2</source>
        <translation>Não foi possível ler a gravação %1: %2</translation>
    </message>
    <message>
        <source>Time [s]</source>
        <translation>Tempo [s]</translation>
    </message>
    <message>
        <source>Speed [rad/s]</source>
        <translation>Velocidade [rad/s]</translation>
    </message>
    <message>
        <source>Recorded speed: %1</source>
        <translation>Velocidade gravada: %1</translation>
    </message>
    <message>
        <source>Voltage [V]</source>
        <translation>Tensão [V]</translation>
    </message>
    <message>
        <source>Recorded voltage</source>
        <translation>Tensão gravada</translation>
    </message>
    <message>
        <source>Residual [rad/s]</source>
        <translation>Resíduo [rad/s]</translation>
    </message>
    <message>
        <source>%1 samples.</source>
        <translation>%1 amostras.</translation>
    </message>
    <message>
        <source>This recording cannot support a fit: %1</source>
        <translation>Este registro não permite um ajuste: %1</translation>
    </message>
    <message>
        <source>The recording %1 cannot support a fit: %2</source>
        <translation>O registro %1 não permite um ajuste: %2</translation>
    </message>
    <message>
        <source>Filtered (%1 Hz low-pass)</source>
        <translation>Filtrada (passa-baixas de %1 Hz)</translation>
    </message>
    <message>
        <source>Fitted model (fit %1 %)</source>
        <translation>Modelo ajustado (ajuste %1 %)</translation>
    </message>
    <message>
        <source>Residual: filtered speed − model</source>
        <translation>Resíduo: velocidade filtrada − modelo</translation>
    </message>
    <message>
        <source>good fit</source>
        <translation>bom ajuste</translation>
    </message>
    <message>
        <source>usable fit, check the plot</source>
        <translation>ajuste utilizável, confira o gráfico</translation>
    </message>
    <message>
        <source>poor fit: the model does not explain this recording</source>
        <translation>ajuste ruim: o modelo não explica este registro</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt;, %2 samples at %3 ms; a %4 V step at %5 s.&lt;br&gt;Fitted: K m = &lt;b&gt;%6&lt;/b&gt; rad/s per V, T = &lt;b&gt;%7&lt;/b&gt; s, H(s) = &lt;b&gt;%8&lt;/b&gt; (now K m = %9 rad/s per V, T = %10 s, %11).&lt;br&gt;NRMSE = &lt;b&gt;%12 %&lt;/b&gt;, fit = &lt;b&gt;%13 %&lt;/b&gt; (%14). Plain least squares (ARX) before refinement: K m = %15 rad/s per V, T = %16 s.</source>
        <translation>&lt;b&gt;%1&lt;/b&gt;, %2 amostras a cada %3 ms; um degrau de %4 V em %5 s.&lt;br&gt;Ajustado: K m = &lt;b&gt;%6&lt;/b&gt; rad/s por V, T = &lt;b&gt;%7&lt;/b&gt; s, H(s) = &lt;b&gt;%8&lt;/b&gt; (atual: K m = %9 rad/s por V, T = %10 s, %11).&lt;br&gt;NRMSE = &lt;b&gt;%12 %&lt;/b&gt;, ajuste = &lt;b&gt;%13 %&lt;/b&gt; (%14). Mínimos quadrados simples (ARX) antes do refinamento: K m = %15 rad/s por V, T = %16 s.</translation>
    </message>
</context>
<context>
    <name>rehab::widgets::OutputLimitEditor</name>
    <message>
        <source>Limit</source>
        <translation>Limitar</translation>
    </message>
    <message>
        <source>Limit the stimulus to the largest value the clinician allows. It must lie inside the D/A converter's range.</source>
        <translation>Limita o estímulo ao maior valor que o clínico permite. Deve estar dentro da faixa do conversor D/A.</translation>
    </message>
    <message>
        <source> V</source>
        <translation> V</translation>
    </message>
    <message>
        <source>Clinical output &amp;limit:</source>
        <translation>&amp;Limite clínico de saída:</translation>
    </message>
    <message>
        <source>None</source>
        <translation>Nenhum</translation>
    </message>
    <message>
        <source>Conditional integration</source>
        <translation>Integração condicional</translation>
    </message>
    <message>
        <source>Back-calculation</source>
        <translation>Retrocálculo (back-calculation)</translation>
    </message>
    <message>
        <source>None, limit after the D/A (firmware)</source>
        <translation>Nenhum, limite depois do D/A (firmware)</translation>
    </message>
    <message>
        <source>How the integral stops winding up while the output is limited. The firmware has no anti-windup: its limit acts on the stimulator after the D/A, and the integrator winds up.</source>
        <translation>Como a integral deixa de acumular enquanto a saída está limitada. O firmware não tem anti-windup: seu limite atua no estimulador depois do D/A, e o integrador acumula.</translation>
    </message>
    <message>
        <source>Anti-&amp;windup:</source>
        <translation>Anti-&amp;windup:</translation>
    </message>
    <message>
        <source>As the firmware: no anti-windup. The limit clips the stimulus after the D/A, the controller does not know it, and the integral winds up while the output is limited.</source>
        <translation>Como o firmware: sem anti-windup. O limite corta o estímulo depois do D/A, o controlador não sabe disso, e a integral acumula enquanto a saída está limitada.</translation>
    </message>
    <message>
        <source>No anti-windup: the integral keeps growing while the output is limited.</source>
        <translation>Sem anti-windup: a integral continua crescendo enquanto a saída está limitada.</translation>
    </message>
    <message>
        <source>Clinical output limit</source>
        <translation>Limite clínico de saída</translation>
    </message>
</context>
<context>
    <name>rehab::widgets::PatientPanel</name>
    <message>
        <source>Patient</source>
        <translation>Paciente</translation>
    </message>
    <message>
        <source>Custom</source>
        <translation>Personalizado</translation>
    </message>
    <message>
        <source>Muscle parameters measured by Law &amp; Shields (2006), thesis table 4.1.</source>
        <translation>Parâmetros musculares medidos por Law &amp; Shields (2006), tabela 4.1 da dissertação.</translation>
    </message>
    <message>
        <source>&amp;Preset:</source>
        <translation>&amp;Predefinição:</translation>
    </message>
    <message>
        <source>Patient's name</source>
        <translation>Nome do paciente</translation>
    </message>
    <message>
        <source>&amp;Name:</source>
        <translation>&amp;Nome:</translation>
    </message>
    <message>
        <source>Record number</source>
        <translation>Número do prontuário</translation>
    </message>
    <message>
        <source>&amp;ID:</source>
        <translation>&amp;ID:</translation>
    </message>
    <message>
        <source> N·s</source>
        <translation> N·s</translation>
    </message>
    <message>
        <source>Static gain β of the muscle: force per unit of stimulus, 0.001 to %1 N·s.</source>
        <translation>Ganho estático β do músculo: força por unidade de estímulo, de 0,001 a %1 N·s.</translation>
    </message>
    <message>
        <source>Static gain &amp;β:</source>
        <translation>Ganho estático &amp;β:</translation>
    </message>
    <message>
        <source>Damping ratio ξ of the muscle response, 0.001 to %1 (below 1: oscillatory).</source>
        <translation>Coeficiente de amortecimento ξ da resposta muscular, de 0,001 a %1 (abaixo de 1: oscilatória).</translation>
    </message>
    <message>
        <source>Damping &amp;ξ:</source>
        <translation>Amortecimento &amp;ξ:</translation>
    </message>
    <message>
        <source> rad/s</source>
        <translation> rad/s</translation>
    </message>
    <message>
        <source>Natural frequency ωn of the muscle, 0.001 to %1 rad/s.</source>
        <translation>Frequência natural ωn do músculo, de 0,001 a %1 rad/s.</translation>
    </message>
    <message>
        <source>Natural frequency ω&amp;n:</source>
        <translation>Frequência natural ω&amp;n:</translation>
    </message>
    <message>
        <source>The muscle force model G(s) = β ωn² / (s² + 2 ξ ωn s + ωn²) (thesis eq. 1.1).</source>
        <translation>O modelo de força muscular G(s) = β ωn² / (s² + 2 ξ ωn s + ωn²) (eq. 1.1 da dissertação).</translation>
    </message>
    <message>
        <source>Model:</source>
        <translation>Modelo:</translation>
    </message>
    <message>
        <source>Notes (session, electrode placement, ...)</source>
        <translation>Observações (sessão, posição dos eletrodos, ...)</translation>
    </message>
    <message>
        <source>N&amp;otes:</source>
        <translation>&amp;Observações:</translation>
    </message>
    <message>
        <source>I&amp;dentify from recording…</source>
        <translation>I&amp;dentificar a partir de um registro…</translation>
    </message>
    <message>
        <source>Fit β, ξ and ωn to a recorded force response to a stimulation step (CSV: time, stimulus, force).</source>
        <translation>Ajusta β, ξ e ωn a uma resposta de força registrada a um degrau de estimulação (CSV: tempo, estímulo, força).</translation>
    </message>
    <message>
        <source>%1 (modified)</source>
        <translation>%1 (modificado)</translation>
    </message>
</context>
<context>
    <name>rehab::widgets::Pic18Panel</name>
    <message>
        <source>sampling time</source>
        <translation>período de amostragem</translation>
    </message>
    <message>
        <source>proportional gain</source>
        <translation>ganho proporcional</translation>
    </message>
    <message>
        <source>integral gain</source>
        <translation>ganho integral</translation>
    </message>
    <message>
        <source>derivative gain</source>
        <translation>ganho derivativo</translation>
    </message>
    <message>
        <source>target force (setpoint)</source>
        <translation>força desejada (referência)</translation>
    </message>
    <message>
        <source>timer count</source>
        <translation>contagem do temporizador</translation>
    </message>
    <message>
        <source>timer setting</source>
        <translation>ajuste do temporizador</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>There is no design to send: %1</source>
        <translation>Não há projeto para enviar: %1</translation>
    </message>
    <message>
        <source>The sampling time cannot be set on the board's timer: %1</source>
        <translation>O período de amostragem não pode ser ajustado no temporizador da placa: %1</translation>
    </message>
    <message>
        <source>Re&amp;fresh</source>
        <translation>A&amp;tualizar</translation>
    </message>
    <message>
        <source>Look again for serial ports (after plugging the cable in).</source>
        <translation>Procurar de novo as portas seriais (depois de conectar o cabo).</translation>
    </message>
    <message>
        <source>&amp;Push configuration...</source>
        <translation>&amp;Enviar configuração...</translation>
    </message>
    <message>
        <source>Send this design's values to the stimulator, then check the board's readout.</source>
        <translation>Envia os valores deste projeto ao estimulador e depois confere a leitura da placa.</translation>
    </message>
    <message>
        <source>R&amp;ead configuration</source>
        <translation>&amp;Ler configuração</translation>
    </message>
    <message>
        <source>Show what the board holds: it prints its configuration when it starts (reset it with SW1 at normal).</source>
        <translation>Mostra o que a placa guarda: ela imprime sua configuração ao iniciar (reinicie-a com SW1 em normal).</translation>
    </message>
    <message>
        <source>&amp;Cancel</source>
        <translation>&amp;Cancelar</translation>
    </message>
    <message>
        <source>Stop now. This is safe at any moment; the result then says what the board holds.</source>
        <translation>Para agora. É seguro a qualquer momento; o resultado diz então o que a placa guarda.</translation>
    </message>
    <message>
        <source>%v of %m characters</source>
        <translation>%v de %m caracteres</translation>
    </message>
    <message>
        <source>Nothing sent yet.</source>
        <translation>Nada enviado ainda.</translation>
    </message>
    <message>
        <source>Stimulator:</source>
        <translation>Estimulador:</translation>
    </message>
    <message>
        <source>Steps</source>
        <translation>Passos</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>Resultado</translation>
    </message>
    <message>
        <source>Virtual stimulator (no hardware needed)</source>
        <translation>Estimulador virtual (sem hardware)</translation>
    </message>
    <message>
        <source>&lt;p&gt;The virtual stimulator is a PIC18F4520 board simulated inside this program, with the thesis's firmware. It lets you try the whole procedure without hardware. The program sets its switch SW1 and resets it for you.&lt;/p&gt;&lt;p&gt;1. Press &lt;b&gt;Push configuration&lt;/b&gt; and check the values.&lt;br&gt;2. Wait for the result (about 10 s).&lt;/p&gt;&lt;p&gt;Its memory is kept in %1.&lt;/p&gt;</source>
        <translation>&lt;p&gt;O estimulador virtual é uma placa PIC18F4520 simulada dentro deste programa, com o firmware da dissertação. Ele permite experimentar todo o procedimento sem hardware. O programa ajusta a chave SW1 e reinicia a placa por você.&lt;/p&gt;&lt;p&gt;1. Pressione &lt;b&gt;Enviar configuração&lt;/b&gt; e confira os valores.&lt;br&gt;2. Aguarde o resultado (cerca de 10 s).&lt;/p&gt;&lt;p&gt;A memória dele fica em %1.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;p&gt;1. Connect the stimulator's serial cable and switch the board on.&lt;br&gt;2. Set switch &lt;b&gt;SW1&lt;/b&gt; to &lt;b&gt;config&lt;/b&gt;.&lt;br&gt;3. Press &lt;b&gt;Push configuration&lt;/b&gt;, check the values, then press the board's &lt;b&gt;reset&lt;/b&gt; button within %1 s.&lt;br&gt;4. Wait for the result (about 10 s). Do not touch the board meanwhile.&lt;br&gt;5. Set SW1 back to &lt;b&gt;normal&lt;/b&gt; and reset the board to stimulate with the new values.&lt;/p&gt;&lt;p&gt;To see what a board holds: set SW1 to normal, press &lt;b&gt;Read configuration&lt;/b&gt; and reset the board.&lt;/p&gt;</source>
        <translation>&lt;p&gt;1. Conecte o cabo serial do estimulador e ligue a placa.&lt;br&gt;2. Coloque a chave &lt;b&gt;SW1&lt;/b&gt; em &lt;b&gt;config&lt;/b&gt;.&lt;br&gt;3. Pressione &lt;b&gt;Enviar configuração&lt;/b&gt;, confira os valores e então pressione o botão de &lt;b&gt;reset&lt;/b&gt; da placa em até %1 s.&lt;br&gt;4. Aguarde o resultado (cerca de 10 s). Não mexa na placa enquanto isso.&lt;br&gt;5. Volte SW1 para &lt;b&gt;normal&lt;/b&gt; e reinicie a placa para estimular com os novos valores.&lt;/p&gt;&lt;p&gt;Para ver o que uma placa guarda: coloque SW1 em normal, pressione &lt;b&gt;Ler configuração&lt;/b&gt; e reinicie a placa.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>The virtual stimulator cannot start.</source>
        <translation>O estimulador virtual não pode iniciar.</translation>
    </message>
    <message>
        <source>No temporary folder for its port: %1</source>
        <translation>Não há pasta temporária para a porta dele: %1</translation>
    </message>
    <message>
        <source>Virtual stimulator: SW1 set to config, board reset (%1).</source>
        <translation>Estimulador virtual: SW1 em config, placa reiniciada (%1).</translation>
    </message>
    <message>
        <source>Virtual stimulator: SW1 set to normal, board reset (%1).</source>
        <translation>Estimulador virtual: SW1 em normal, placa reiniciada (%1).</translation>
    </message>
    <message>
        <source>there is no design in this tab.</source>
        <translation>não há projeto nesta aba.</translation>
    </message>
    <message>
        <source>This design cannot be sent to the stimulator.</source>
        <translation>Este projeto não pode ser enviado ao estimulador.</translation>
    </message>
    <message>
        <source>Nothing was sent. Change the design until the gains can be sent, then push again.</source>
        <translation>Nada foi enviado. Altere o projeto até que os ganhos possam ser enviados e envie de novo.</translation>
    </message>
    <message>
        <source>the virtual stimulator</source>
        <translation>o estimulador virtual</translation>
    </message>
    <message>
        <source>Push the configuration?</source>
        <translation>Enviar a configuração?</translation>
    </message>
    <message>
        <source>&lt;p&gt;Send these values to %1?&lt;/p&gt;%2&lt;p&gt;The board's previous configuration is overwritten.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Enviar estes valores para %1?&lt;/p&gt;%2&lt;p&gt;A configuração anterior da placa será substituída.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Send</source>
        <translation>Enviar</translation>
    </message>
    <message>
        <source>Push cancelled: nothing was sent.</source>
        <translation>Envio cancelado: nada foi enviado.</translation>
    </message>
    <message>
        <source>Waiting for the virtual stimulator's prompt...</source>
        <translation>Aguardando o pedido do estimulador virtual...</translation>
    </message>
    <message>
        <source>Waiting for the board's prompt: set SW1 to config and reset the board now.</source>
        <translation>Aguardando o pedido da placa: coloque SW1 em config e reinicie a placa agora.</translation>
    </message>
    <message>
        <source>Waiting for the virtual stimulator's readout...</source>
        <translation>Aguardando a leitura do estimulador virtual...</translation>
    </message>
    <message>
        <source>Waiting for the board's readout: set SW1 to normal and reset the board now.</source>
        <translation>Aguardando a leitura da placa: coloque SW1 em normal e reinicie a placa agora.</translation>
    </message>
    <message>
        <source>All %1 characters were echoed; checking the board's readout...</source>
        <translation>Os %1 caracteres foram ecoados; conferindo a leitura da placa...</translation>
    </message>
    <message>
        <source>Sending %1: character %2 of %3.</source>
        <translation>Enviando %1: caractere %2 de %3.</translation>
    </message>
    <message>
        <source>%1 of %2 characters confirmed by their echo, in %3 s.</source>
        <translation>%1 de %2 caracteres confirmados pelo eco, em %3 s.</translation>
    </message>
    <message>
        <source>%1: sent %2, the board holds %3.</source>
        <translation>%1: enviado %2, a placa guarda %3.</translation>
    </message>
    <message>
        <source>%1: sent %2, not stored; the board uses its default %3.</source>
        <translation>%1: enviado %2, não gravado; a placa usa seu padrão %3.</translation>
    </message>
    <message>
        <source>%1: not confirmed.</source>
        <translation>%1: não confirmado.</translation>
    </message>
    <message>
        <source>Verified: the stimulator holds exactly the values of this design.</source>
        <translation>Verificado: o estimulador guarda exatamente os valores deste projeto.</translation>
    </message>
    <message>
        <source>NOT verified: the stimulator does not hold this design. Do not use it on a patient.</source>
        <translation>NÃO verificado: o estimulador não guarda este projeto. Não o use em um paciente.</translation>
    </message>
    <message>
        <source>NOT verified: the push broke off; the stimulator holds a partial configuration. Do not use it on a patient.</source>
        <translation>NÃO verificado: o envio foi interrompido; o estimulador guarda uma configuração parcial. Não o use em um paciente.</translation>
    </message>
    <message>
        <source>NOT verified: nothing was stored.</source>
        <translation>NÃO verificado: nada foi gravado.</translation>
    </message>
    <message>
        <source>Cancelled: the stimulator holds a partial configuration. Do not use it on a patient.</source>
        <translation>Cancelado: o estimulador guarda uma configuração parcial. Não o use em um paciente.</translation>
    </message>
    <message>
        <source>Cancelled: nothing was stored.</source>
        <translation>Cancelado: nada foi gravado.</translation>
    </message>
    <message>
        <source>The audit log could not be written: %1</source>
        <translation>O registro de auditoria não pôde ser gravado: %1</translation>
    </message>
    <message>
        <source>Configuration verified.</source>
        <translation>Configuração verificada.</translation>
    </message>
    <message>
        <source>Configuration NOT verified.</source>
        <translation>Configuração NÃO verificada.</translation>
    </message>
    <message>
        <source>The board's configuration could not be read.</source>
        <translation>A configuração da placa não pôde ser lida.</translation>
    </message>
    <message>
        <source>%1 = %2</source>
        <translation>%1 = %2</translation>
    </message>
    <message>
        <source>%1 = %2 (not stored: the firmware's default)</source>
        <translation>%1 = %2 (não gravado: padrão do firmware)</translation>
    </message>
    <message>
        <source>%1: this design has %2, the board %3.</source>
        <translation>%1: este projeto tem %2, a placa %3.</translation>
    </message>
    <message>
        <source>The board holds exactly the values of this design.</source>
        <translation>A placa guarda exatamente os valores deste projeto.</translation>
    </message>
    <message>
        <source>The board does NOT hold the values of this design.</source>
        <translation>A placa NÃO guarda os valores deste projeto.</translation>
    </message>
    <message>
        <source>The board holds:</source>
        <translation>A placa guarda:</translation>
    </message>
    <message>
        <source>The serial port of the stimulator, or the virtual stimulator to try everything without hardware. Any path can be typed in: the link of a running "rehabctl devsim pic18f4520", or /dev/ttyUSB0.</source>
        <translation>A porta serial do estimulador, ou o estimulador virtual para experimentar tudo sem hardware. Qualquer caminho pode ser digitado: o link de um "rehabctl devsim pic18f4520" em execução, ou /dev/ttyUSB0.</translation>
    </message>
    <message>
        <source>The window was closed during the push. %1</source>
        <translation>A janela foi fechada durante o envio. %1</translation>
    </message>
    <message>
        <source>What was exchanged</source>
        <translation>O que foi trocado</translation>
    </message>
    <message>
        <source>Blue: sent by this computer; black: the board's texts and echoes.</source>
        <translation>Azul: enviado por este computador; preto: textos e ecos da placa.</translation>
    </message>
    <message>
        <source>Reading back what the virtual stimulator now holds (it is reset with SW1 at normal)...</source>
        <translation>Lendo o que o estimulador virtual guarda agora (ele é reiniciado com SW1 em normal)...</translation>
    </message>
    <message>
        <source>To see what the board now holds: disconnect the electrodes, set SW1 to normal and reset the board within %1 s; its boot readout is read back (Cancel skips this).</source>
        <translation>Para ver o que a placa guarda agora: desconecte os eletrodos, coloque SW1 em normal e reinicie a placa em até %1 s; a leitura da inicialização é lida de volta (Cancelar pula esta etapa).</translation>
    </message>
    <message>
        <source>Reading the board's boot readout back after the fault.</source>
        <translation>Lendo de volta a leitura de inicialização da placa após a falha.</translation>
    </message>
    <message>
        <source>What the board holds could not be read back: %1 Read it with "Read configuration" before the board is used.</source>
        <translation>Não foi possível ler de volta o que a placa guarda: %1 Leia com "Ler configuração" antes de usar a placa.</translation>
    </message>
    <message>
        <source>as sent</source>
        <translation>como enviado</translation>
    </message>
    <message>
        <source>DIFFERENT</source>
        <translation>DIFERENTE</translation>
    </message>
    <message>
        <source>not stored: the firmware runs its default</source>
        <translation>não gravado: o firmware usa o seu padrão</translation>
    </message>
    <message>
        <source>The board now holds (its boot readout), field by field:</source>
        <translation>A placa guarda agora (leitura da inicialização), campo a campo:</translation>
    </message>
    <message>
        <source>sent</source>
        <translation>enviado</translation>
    </message>
    <message>
        <source>holds</source>
        <translation>guarda</translation>
    </message>
</context>
<context>
    <name>rehab::widgets::PortCombo</name>
    <message>
        <source>a port, e.g. /dev/ttyUSB0, or a devsim link</source>
        <translation>uma porta, p. ex. /dev/ttyUSB0, ou um link do devsim</translation>
    </message>
    <message>
        <source>%1 (rehabctl devsim, %2)</source>
        <translation>%1 (rehabctl devsim, %2)</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>%1 (used recently)</source>
        <translation>%1 (usada recentemente)</translation>
    </message>
</context>
<context>
    <name>rehab::widgets::PressureCalibration</name>
    <message>
        <source>The pressure that reads as the sensor's full scale (the DSP's flow sensor full scale).</source>
        <translation>A pressão lida como fundo de escala do sensor (o fundo de escala do sensor de fluxo do DSP).</translation>
    </message>
    <message>
        <source>A puff or sip starts when the pressure passes it.</source>
        <translation>Um sopro ou sucção começa quando a pressão o ultrapassa.</translation>
    </message>
    <message>
        <source>The puff or sip ends when the pressure falls below the soft threshold minus the deadband.</source>
        <translation>O sopro ou sucção termina quando a pressão cai abaixo do limiar suave menos a zona morta.</translation>
    </message>
    <message>
        <source>A puff or sip that passes it stops the chair at once, whatever its length (0: none).</source>
        <translation>Um sopro ou sucção que o ultrapassa para a cadeira na hora, qualquer que seja sua duração (0: nenhum).</translation>
    </message>
    <message>
        <source>Sensor full scale:</source>
        <translation>Fundo de escala do sensor:</translation>
    </message>
    <message>
        <source>Soft threshold:</source>
        <translation>Limiar suave:</translation>
    </message>
    <message>
        <source>Deadband:</source>
        <translation>Zona morta:</translation>
    </message>
    <message>
        <source>Hard threshold:</source>
        <translation>Limiar forte:</translation>
    </message>
    <message>
        <source>pressure</source>
        <translation>pressão</translation>
    </message>
    <message>
        <source>chair time (s)</source>
        <translation>tempo da cadeira (s)</translation>
    </message>
    <message>
        <source>pressure (hPa)</source>
        <translation>pressão (hPa)</translation>
    </message>
    <message>
        <source>Drag a line to set its level: blue soft threshold, grey dashed release (soft minus deadband), red hard threshold; puff above 0, sip below.</source>
        <translation>Arraste uma linha para ajustar seu nível: azul o limiar suave, cinza tracejada a liberação (suave menos zona morta), vermelha o limiar forte; sopro acima de 0, sucção abaixo.</translation>
    </message>
    <message>
        <source>&amp;Record</source>
        <translation>&amp;Gravar</translation>
    </message>
    <message>
        <source>Keeps the pressure from the chair's telemetry until pressed again.</source>
        <translation>Guarda a pressão da telemetria da cadeira até ser pressionado de novo.</translation>
    </message>
    <message>
        <source>Save recording...</source>
        <translation>Salvar gravação...</translation>
    </message>
    <message>
        <source>&amp;Decode</source>
        <translation>&amp;Decodificar</translation>
    </message>
    <message>
        <source>Decodes the recording with these thresholds and the chair's pulse windows.</source>
        <translation>Decodifica a gravação com estes limiares e as janelas de pulso da cadeira.</translation>
    </message>
    <message>
        <source>Use in the chair setup</source>
        <translation>Usar na configuração da cadeira</translation>
    </message>
    <message>
        <source>Puts these thresholds into the chair's sip-and-puff setup as fractions of the full scale; Push sends them to the chair.</source>
        <translation>Coloca estes limiares na configuração de sopro e sucção da cadeira como frações do fundo de escala; Enviar os grava na cadeira.</translation>
    </message>
    <message>
        <source>Record puffs and sips, then Decode.</source>
        <translation>Grave sopros e sucções e depois Decodifique.</translation>
    </message>
    <message>
        <source>no hard level</source>
        <translation>sem nível forte</translation>
    </message>
    <message>
        <source>As fractions of the full scale: threshold %1, hysteresis %2; %3.</source>
        <translation>Como frações do fundo de escala: limiar %1, histerese %2; %3.</translation>
    </message>
    <message>
        <source>Recording the chair's pressure (start the telemetry)...</source>
        <translation>Gravando a pressão da cadeira (inicie a telemetria)...</translation>
    </message>
    <message>
        <source>Recorded %1 samples over %2 s.</source>
        <translation>Gravadas %1 amostras em %2 s.</translation>
    </message>
    <message>
        <source>Stop &amp;recording</source>
        <translation>Parar a &amp;gravação</translation>
    </message>
    <message>
        <source>Save the pressure recording</source>
        <translation>Salvar a gravação de pressão</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>Arquivos CSV (*.csv)</translation>
    </message>
    <message>
        <source>Not saved: %1</source>
        <translation>Não salvo: %1</translation>
    </message>
    <message>
        <source>Saved %1 (t_s, pressure_hpa).</source>
        <translation>Salvo %1 (t_s, pressure_hpa).</translation>
    </message>
    <message>
        <source>Not decoded: %1</source>
        <translation>Não decodificado: %1</translation>
    </message>
    <message>
        <source>puff</source>
        <translation>sopro</translation>
    </message>
    <message>
        <source>sip</source>
        <translation>sucção</translation>
    </message>
    <message>
        <source>%1 s: %2 (hard %3: stop at once)</source>
        <translation>%1 s: %2 (%3 forte: parada imediata)</translation>
    </message>
    <message>
        <source>%1 s: %2 (%3 of %4 s)</source>
        <translation>%1 s: %2 (%3 de %4 s)</translation>
    </message>
    <message>
        <source>%1 s: rejected: %2</source>
        <translation>%1 s: rejeitado: %2</translation>
    </message>
    <message>
        <source>No puff or sip passed the soft threshold.</source>
        <translation>Nenhum sopro ou sucção ultrapassou o limiar suave.</translation>
    </message>
    <message>
        <source>hard %1 (sp_hard_threshold)</source>
        <translation>forte %1 (sp_hard_threshold)</translation>
    </message>
</context>
<context>
    <name>rehab::widgets::ProfilePanel</name>
    <message>
        <source>Driving profiles</source>
        <translation>Perfis de condução</translation>
    </message>
    <message>
        <source>The profile picked here is the active one: the command speeds, ramps and decoder fields edit it, the simulations drive with it and the push sends it to the chair.</source>
        <translation>O perfil escolhido aqui é o ativo: os campos de velocidades dos comandos, rampas e decodificador o editam, as simulações rodam com ele e o envio o manda para a cadeira.</translation>
    </message>
    <message>
        <source>Acti&amp;ve profile:</source>
        <translation>Perfil ati&amp;vo:</translation>
    </message>
    <message>
        <source>Add</source>
        <translation>Adicionar</translation>
    </message>
    <message>
        <source>Duplicate</source>
        <translation>Duplicar</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Excluir</translation>
    </message>
    <message>
        <source>&amp;Name:</source>
        <translation>&amp;Nome:</translation>
    </message>
    <message>
        <source>For the &amp;attendant</source>
        <translation>Para o &amp;acompanhante</translation>
    </message>
    <message>
        <source>Mark this profile as the attendant's (at most one profile).</source>
        <translation>Marca este perfil como o do acompanhante (no máximo um perfil).</translation>
    </message>
    <message>
        <source> m/s²</source>
        <translation> m/s²</translation>
    </message>
    <message>
        <source>The ramp on the speed while it shrinks, braking included (%1 to %2 m/s²).</source>
        <translation>A rampa da velocidade enquanto ela diminui, frenagem incluída (%1 a %2 m/s²).</translation>
    </message>
    <message>
        <source>&amp;Deceleration:</source>
        <translation>&amp;Desaceleração:</translation>
    </message>
    <message>
        <source> %</source>
        <translation> %</translation>
    </message>
    <message>
        <source>A low-pass on the command against tremor: 100 % is a 1 s time constant. Stronger damping, longer stopping distance.</source>
        <translation>Um passa-baixa no comando contra tremor: 100 % é uma constante de tempo de 1 s. Amortecimento mais forte, distância de parada maior.</translation>
    </message>
    <message>
        <source>&amp;Tremor damping:</source>
        <translation>Amortecimento de &amp;tremor:</translation>
    </message>
    <message>
        <source> hPa</source>
        <translation> hPa</translation>
    </message>
    <message>
        <source>A puff or sip above this pressure stops the chair at once; 0: no hard level.</source>
        <translation>Um sopro ou sucção acima desta pressão para a cadeira na hora; 0: sem nível forte.</translation>
    </message>
    <message>
        <source>&amp;Hard threshold:</source>
        <translation>Limiar &amp;forte:</translation>
    </message>
    <message>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <source>The largest stopping distance allowed from the profile's top speeds; a push over it asks for a confirmation.</source>
        <translation>A maior distância de parada permitida a partir das velocidades máximas do perfil; um envio acima dela pede confirmação.</translation>
    </message>
    <message>
        <source>&amp;Braking limit:</source>
        <translation>Limite de &amp;frenagem:</translation>
    </message>
    <message>
        <source>Driving with profile "%1".</source>
        <translation>Conduzindo com o perfil "%1".</translation>
    </message>
    <message>
        <source>%1 (attendant)</source>
        <translation>%1 (acompanhante)</translation>
    </message>
    <message>
        <source>Stops in %1 m from %2 m/s forward and %3 m from %4 m/s in reverse; limit %5 m.</source>
        <translation>Para em %1 m a partir de %2 m/s para frente e em %3 m a partir de %4 m/s em ré; limite de %5 m.</translation>
    </message>
    <message>
        <source>Over the braking limit: %1</source>
        <translation>Acima do limite de frenagem: %1</translation>
    </message>
    <message>
        <source>Another profile is named "%1": the name is not used.</source>
        <translation>Outro perfil se chama "%1": o nome não é usado.</translation>
    </message>
    <message>
        <source>A driving profile needs a name.</source>
        <translation>Um perfil de condução precisa de um nome.</translation>
    </message>
    <message>
        <source>%1 (copy)</source>
        <translation>%1 (cópia)</translation>
    </message>
    <message>
        <source>Profile %1</source>
        <translation>Perfil %1</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <source>Added profile "%1"; it is the active one.</source>
        <translation>Perfil "%1" adicionado; ele é o ativo.</translation>
    </message>
    <message>
        <source>Delete the driving profile "%1"?</source>
        <translation>Excluir o perfil de condução "%1"?</translation>
    </message>
    <message>
        <source>Delete profile</source>
        <translation>Excluir perfil</translation>
    </message>
    <message>
        <source>Deleted profile "%1"; "%2" is the active one.</source>
        <translation>Perfil "%1" excluído; "%2" é o ativo.</translation>
    </message>
</context>
<context>
    <name>rehab::widgets::RegionPlot</name>
    <message>
        <source>Drag the marker (or click the plot) to choose Kp and Ki; drag empty space to pan, wheel to zoom.</source>
        <translation>Arraste o marcador (ou clique no gráfico) para escolher Kp e Ki; arraste um espaço vazio para mover a vista, use a roda para ampliar.</translation>
    </message>
    <message>
        <source>Kp</source>
        <translation>Kp</translation>
    </message>
    <message>
        <source>Ki</source>
        <translation>Ki</translation>
    </message>
    <message>
        <source>unstable when sampled</source>
        <translation>instável quando amostrada</translation>
    </message>
    <message>
        <source>unstable</source>
        <translation>instável</translation>
    </message>
</context>
<context>
    <name>rehab::widgets::ReportDetailsDialog</name>
    <message>
        <source>Report details</source>
        <translation>Dados do relatório</translation>
    </message>
    <message>
        <source>These go on the report for the patient's record, above the signature line.</source>
        <translation>Estes dados entram no relatório para o prontuário do paciente, acima da linha de assinatura.</translation>
    </message>
    <message>
        <source>name of the clinician or engineer</source>
        <translation>nome do profissional de saúde ou engenheiro</translation>
    </message>
    <message>
        <source>&amp;Prepared by:</source>
        <translation>&amp;Elaborado por:</translation>
    </message>
    <message>
        <source>&amp;Clinic:</source>
        <translation>&amp;Clínica:</translation>
    </message>
    <message>
        <source>&amp;Session date:</source>
        <translation>Data da &amp;sessão:</translation>
    </message>
</context>
<context>
    <name>rehab::widgets::ResponsePlot</name>
    <message>
        <source>Drag to pan, wheel to zoom, double-click to reset the view.</source>
        <translation>Arraste para mover, use a roda para zoom, clique duplo para restaurar a vista.</translation>
    </message>
    <message>
        <source>Rehab Control Workbench plot</source>
        <translation>Gráfico do Rehab Control Workbench</translation>
    </message>
    <message>
        <source>Unknown image type "%1": use a file name ending in .png, .svg or .pdf.</source>
        <translation>Tipo de imagem desconhecido "%1": use um nome de arquivo terminado em .png, .svg ou .pdf.</translation>
    </message>
    <message>
        <source>Could not write the plot to %1; check that the folder exists and is writable.</source>
        <translation>Não foi possível gravar o gráfico em %1; verifique se a pasta existe e permite gravação.</translation>
    </message>
</context>
<context>
    <name>rehab::widgets::ResultsPanel</name>
    <message>
        <source>PID gains (as sent to the stimulator)</source>
        <translation>Ganhos do PID (como enviados ao estimulador)</translation>
    </message>
    <message>
        <source>Kp</source>
        <translation>Kp</translation>
    </message>
    <message>
        <source>Proportional gain</source>
        <translation>Ganho proporcional</translation>
    </message>
    <message>
        <source>Ki</source>
        <translation>Ki</translation>
    </message>
    <message>
        <source>Integral gain [1/s]</source>
        <translation>Ganho integral [1/s]</translation>
    </message>
    <message>
        <source>Kd</source>
        <translation>Kd</translation>
    </message>
    <message>
        <source>Derivative gain [s]</source>
        <translation>Ganho derivativo [s]</translation>
    </message>
    <message>
        <source>Ti</source>
        <translation>Ti</translation>
    </message>
    <message>
        <source>Integral time Ti = Kp/Ki [s]</source>
        <translation>Tempo integral Ti = Kp/Ki [s]</translation>
    </message>
    <message>
        <source>Td</source>
        <translation>Td</translation>
    </message>
    <message>
        <source>Derivative time Td = Kd/Kp [s]</source>
        <translation>Tempo derivativo Td = Kd/Kp [s]</translation>
    </message>
    <message>
        <source>Ts</source>
        <translation>Ts</translation>
    </message>
    <message>
        <source>Sampling time as sent to the stimulator [s]</source>
        <translation>Tempo de amostragem como enviado ao estimulador [s]</translation>
    </message>
    <message>
        <source>Copy all</source>
        <translation>Copiar tudo</translation>
    </message>
    <message>
        <source>Copy Kp, Ki, Kd, Ti, Td and Ts to the clipboard (Ctrl+Shift+C).</source>
        <translation>Copia Kp, Ki, Kd, Ti, Td e Ts para a área de transferência (Ctrl+Shift+C).</translation>
    </message>
    <message>
        <source>Simulated step response</source>
        <translation>Resposta ao degrau simulada</translation>
    </message>
    <message>
        <source>Digital implementation</source>
        <translation>Implementação digital</translation>
    </message>
    <message>
        <source>Warnings</source>
        <translation>Avisos</translation>
    </message>
    <message>
        <source>Copy</source>
        <translation>Copiar</translation>
    </message>
    <message>
        <source>Copy %1 to the clipboard</source>
        <translation>Copia %1 para a área de transferência</translation>
    </message>
    <message>
        <source>No design:</source>
        <translation>Sem projeto:</translation>
    </message>
    <message>
        <source>Not simulated:</source>
        <translation>Não simulado:</translation>
    </message>
    <message>
        <source>The PID gains were computed. The simulated settling time is %1 s for the %2 % criterion.</source>
        <translation>Os ganhos do PID foram calculados. O tempo de estabelecimento simulado é de %1 s para o critério de %2 %.</translation>
    </message>
    <message>
        <source>The PID gains were computed, but the simulated response does not settle within %1 s.</source>
        <translation>Os ganhos do PID foram calculados, mas a resposta simulada não se estabelece em %1 s.</translation>
    </message>
    <message>
        <source>Rise time (%1-%2 %)</source>
        <translation>Tempo de subida (%1-%2 %)</translation>
    </message>
    <message>
        <source>s</source>
        <translation>s</translation>
    </message>
    <message>
        <source>Settling time (±%1 %)</source>
        <translation>Tempo de estabelecimento (±%1 %)</translation>
    </message>
    <message>
        <source>not settled</source>
        <translation>não estabelecido</translation>
    </message>
    <message>
        <source>Overshoot</source>
        <translation>Sobressinal</translation>
    </message>
    <message>
        <source>%</source>
        <translation>%</translation>
    </message>
    <message>
        <source>Peak</source>
        <translation>Pico</translation>
    </message>
    <message>
        <source>%1 at %2</source>
        <translation>%1 em %2</translation>
    </message>
    <message>
        <source>V</source>
        <translation>V</translation>
    </message>
    <message>
        <source>Final value</source>
        <translation>Valor final</translation>
    </message>
    <message>
        <source>Steady-state error</source>
        <translation>Erro em regime permanente</translation>
    </message>
    <message>
        <source>Force signal range</source>
        <translation>Faixa do sinal de força</translation>
    </message>
    <message>
        <source>%1 to %2</source>
        <translation>%1 a %2</translation>
    </message>
    <message>
        <source>Controller output range</source>
        <translation>Faixa da saída do controlador</translation>
    </message>
    <message>
        <source>A/D bits needed</source>
        <translation>Bits necessários no A/D</translation>
    </message>
    <message>
        <source>%1 (exactly %2)</source>
        <translation>%1 (exatamente %2)</translation>
    </message>
    <message>
        <source>log2(range / precision), thesis eq. 2.7</source>
        <translation>log2(faixa / precisão), eq. 2.7 da dissertação</translation>
    </message>
    <message>
        <source>D/A bits needed</source>
        <translation>Bits necessários no D/A</translation>
    </message>
    <message>
        <source>log2(range × static gain / precision), thesis eq. 2.8</source>
        <translation>log2(faixa × ganho estático / precisão), eq. 2.8 da dissertação</translation>
    </message>
    <message>
        <source>Word length</source>
        <translation>Comprimento de palavra</translation>
    </message>
    <message>
        <source>%1 bits (%2 = 2^%3)</source>
        <translation>%1 bits (%2 = 2^%3)</translation>
    </message>
    <message>
        <source>The smallest of Kp, Ki, Kd and Ki·Ts needs ceil(−log2) mantissa bits plus a sign bit.</source>
        <translation>O menor de Kp, Ki, Kd e Ki·Ts precisa de ceil(−log2) bits de mantissa mais um bit de sinal.</translation>
    </message>
    <message>
        <source>Timer 0 increments N</source>
        <translation>Incrementos N do Timer 0</translation>
    </message>
    <message>
        <source>N = Ts × f / 4, loaded as 65536 − N</source>
        <translation>N = Ts × f / 4, carregado como 65536 − N</translation>
    </message>
    <message>
        <source>Prescaler / T0CON code</source>
        <translation>Prescaler / código T0CON</translation>
    </message>
    <message>
        <source>1:%1 / %2</source>
        <translation>1:%1 / %2</translation>
    </message>
    <message>
        <source>The firmware writes T0CON = 0x80 + code.</source>
        <translation>O firmware escreve T0CON = 0x80 + código.</translation>
    </message>
    <message>
        <source>Real sampling period</source>
        <translation>Período de amostragem real</translation>
    </message>
    <message>
        <source>Timer 0</source>
        <translation>Timer 0</translation>
    </message>
    <message>
        <source>No warnings: the design can be sent to the stimulator.</source>
        <translation>Nenhum aviso: o projeto pode ser enviado ao estimulador.</translation>
    </message>
    <message>
        <source>Stability margins (digital loop)</source>
        <translation>Margens de estabilidade (malha digital)</translation>
    </message>
    <message>
        <source>µs</source>
        <translation>µs</translation>
    </message>
    <message>
        <source>Float costs: Microchip AN575 worst cases; bounds %1 to %2.</source>
        <translation>Custos de float: piores casos da nota AN575 da Microchip; limites de %1 a %2.</translation>
    </message>
    <message>
        <source>Interrupt routine</source>
        <translation>Rotina de interrupção</translation>
    </message>
    <message>
        <source>%1, %2 idle</source>
        <translation>%1, %2 livre</translation>
    </message>
    <message>
        <source>Computation delay (interrupt)</source>
        <translation>Atraso (interrupção)</translation>
    </message>
    <message>
        <source>Computation delay (entered)</source>
        <translation>Atraso (informado)</translation>
    </message>
    <message>
        <source>Computation delay</source>
        <translation>Atraso de computação</translation>
    </message>
    <message>
        <source>From the A/D sample to the D/A write, in the firmware's loop and its margins: %1.</source>
        <translation>Da amostra do A/D à escrita no D/A, na malha do firmware e nas suas margens: %1.</translation>
    </message>
    <message>
        <source>Show the interrupt routine</source>
        <translation>Mostrar a rotina de interrupção</translation>
    </message>
    <message>
        <source>Each operation of the PIC18F4520's interrupt routine: how many, its instruction cycles and its time at the chosen clock.</source>
        <translation>Cada operação da rotina de interrupção do PIC18F4520: quantas vezes, seus ciclos de instrução e seu tempo na frequência escolhida.</translation>
    </message>
    <message>
        <source>Operation</source>
        <translation>Operação</translation>
    </message>
    <message>
        <source>Count</source>
        <translation>Quantidade</translation>
    </message>
    <message>
        <source>Cycles</source>
        <translation>Ciclos</translation>
    </message>
    <message>
        <source>Hide the interrupt routine</source>
        <translation>Ocultar a rotina de interrupção</translation>
    </message>
    <message>
        <source>Total at %1 MHz (%2 to %3 µs)</source>
        <translation>Total a %1 MHz (%2 a %3 µs)</translation>
    </message>
    <message>
        <source>up to %1: overruns the period (%2 periods)</source>
        <translation>até %1: excede o período (%2 períodos)</translation>
    </message>
</context>
<context>
    <name>rehab::widgets::RobustnessView</name>
    <message>
        <source>Family of patients</source>
        <translation>Família de pacientes</translation>
    </message>
    <message>
        <source>Uncertainty of the static gain β, around the patient's value.</source>
        <translation>Incerteza do ganho estático β, em torno do valor do paciente.</translation>
    </message>
    <message>
        <source>Uncertainty of the damping ξ, around the patient's value.</source>
        <translation>Incerteza do amortecimento ξ, em torno do valor do paciente.</translation>
    </message>
    <message>
        <source>Uncertainty of the natural frequency ωn, around the patient's value.</source>
        <translation>Incerteza da frequência natural ωn, em torno do valor do paciente.</translation>
    </message>
    <message>
        <source>β range:</source>
        <translation>Faixa de β:</translation>
    </message>
    <message>
        <source>ξ range:</source>
        <translation>Faixa de ξ:</translation>
    </message>
    <message>
        <source>ωn range:</source>
        <translation>Faixa de ωn:</translation>
    </message>
    <message>
        <source>Monte Carlo</source>
        <translation>Monte Carlo</translation>
    </message>
    <message>
        <source>Grid</source>
        <translation>Grade</translation>
    </message>
    <message>
        <source>Monte Carlo draws patients at random in the ranges (the same seed gives the same patients); the grid takes every combination of evenly spaced values.</source>
        <translation>Monte Carlo sorteia pacientes nas faixas (a mesma semente dá os mesmos pacientes); a grade toma todas as combinações de valores igualmente espaçados.</translation>
    </message>
    <message>
        <source>Sampling:</source>
        <translation>Amostragem:</translation>
    </message>
    <message>
        <source>How many patients to draw (200 take about a tenth of a second).</source>
        <translation>Quantos pacientes sortear (200 levam cerca de um décimo de segundo).</translation>
    </message>
    <message>
        <source>Patients:</source>
        <translation>Pacientes:</translation>
    </message>
    <message>
        <source>The random seed: the same seed gives the same family.</source>
        <translation>A semente aleatória: a mesma semente dá a mesma família.</translation>
    </message>
    <message>
        <source>Seed:</source>
        <translation>Semente:</translation>
    </message>
    <message>
        <source>Grid points:</source>
        <translation>Pontos da grade:</translation>
    </message>
    <message>
        <source>Simulating the family…</source>
        <translation>Simulando a família…</translation>
    </message>
    <message>
        <source>%1 patients simulated in %2 ms.</source>
        <translation>%1 pacientes simulados em %2 ms.</translation>
    </message>
    <message>
        <source>Meeting the specification: &lt;b&gt;%1 %&lt;/b&gt;</source>
        <translation>Atendendo à especificação: &lt;b&gt;%1 %&lt;/b&gt;</translation>
    </message>
    <message>
        <source>Unstable or never settling: %1</source>
        <translation>Instáveis ou sem estabelecimento: %1</translation>
    </message>
    <message>
        <source>D/A wrap-around: %1</source>
        <translation>Estouro circular do D/A: %1</translation>
    </message>
    <message>
        <source>Gains: Kp = %1, Ki = %2, Kd = %3</source>
        <translation>Ganhos: Kp = %1, Ki = %2, Kd = %3</translation>
    </message>
    <message>
        <source>Settling time [s]:</source>
        <translation>Tempo de estabelecimento [s]:</translation>
    </message>
    <message>
        <source>Overshoot [%]:</source>
        <translation>Sobressinal [%]:</translation>
    </message>
    <message>
        <source>Steady-state error:</source>
        <translation>Erro em regime permanente:</translation>
    </message>
    <message>
        <source>Peak output [V]:</source>
        <translation>Saída de pico [V]:</translation>
    </message>
    <message>
        <source>Robustness: %1 % of %2 patients meet the specification.</source>
        <translation>Robustez: %1 % de %2 pacientes atendem à especificação.</translation>
    </message>
    <message>
        <source>Worst patient: %1 (settling time %2, overshoot %3 %)</source>
        <translation>Pior paciente: %1 (tempo de estabelecimento %2, sobressinal %3 %)</translation>
    </message>
    <message>
        <source>β range</source>
        <translation>Faixa de β</translation>
    </message>
    <message>
        <source>ξ range</source>
        <translation>Faixa de ξ</translation>
    </message>
    <message>
        <source>ωn range</source>
        <translation>Faixa de ωn</translation>
    </message>
    <message>
        <source>Patients</source>
        <translation>Pacientes</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>Semente</translation>
    </message>
    <message>
        <source>Grid points</source>
        <translation>Pontos da grade</translation>
    </message>
    <message>
        <source>&amp;Recompute now</source>
        <translation>&amp;Recalcular agora</translation>
    </message>
    <message>
        <source>The family is recomputed by itself after every change; this runs it again at once.</source>
        <translation>A família é recalculada sozinha após cada mudança; isto a simula de novo imediatamente.</translation>
    </message>
    <message>
        <source>The family is simulated when this view is shown, and again after every change.</source>
        <translation>A família é simulada quando esta vista é mostrada, e de novo após cada mudança.</translation>
    </message>
    <message>
        <source>The patient or the design changed since this run: it is simulated again when this view is shown. The report leaves an out-of-date run out.</source>
        <translation>O paciente ou o projeto mudou desde esta simulação: ela é refeita quando esta vista for mostrada. O relatório omite uma simulação desatualizada.</translation>
    </message>
    <message>
        <source>Not computed: %1 Correct the red fields.</source>
        <translation>Não calculado: %1 Corrija os campos em vermelho.</translation>
    </message>
    <message>
        <source>Simulating a coarser grid first, then the whole family…</source>
        <translation>Simulando primeiro uma grade mais grossa, depois a família inteira…</translation>
    </message>
    <message>
        <source>Simulating the first %1 patients, then the whole family…</source>
        <translation>Simulando os primeiros %1 pacientes, depois a família inteira…</translation>
    </message>
    <message>
        <source>A coarser grid of %1 patients shown (simulated in %2 ms); simulating the whole family…</source>
        <translation>Uma grade mais grossa de %1 pacientes mostrada (simulada em %2 ms); simulando a família inteira…</translation>
    </message>
    <message>
        <source>First %1 patients shown (simulated in %2 ms); simulating the whole family…</source>
        <translation>Primeiros %1 pacientes mostrados (simulados em %2 ms); simulando a família inteira…</translation>
    </message>
    <message>
        <source>Values per parameter; the grid has this number cubed patients, times this number again for each recruitment spread set.</source>
        <translation>Valores por parâmetro; a grade tem este número ao cubo de pacientes, vezes este número de novo para cada dispersão de recrutamento definida.</translation>
    </message>
    <message>
        <source>The controller linearizes with the nominal recruitment curve (the patient's, from Stimulator &gt; Stimulation); the patients' own curves spread by this much around it.</source>
        <translation>O controlador lineariza com a curva de recrutamento nominal (a do paciente, em Estimulador &gt; Estimulação); as curvas próprias dos pacientes se dispersam isto em torno dela.</translation>
    </message>
    <message>
        <source>Threshold spread</source>
        <translation>Dispersão do limiar</translation>
    </message>
    <message>
        <source>Uncertainty of the recruitment threshold. A patient whose threshold lies above the nominal one gets no force until the integrator crosses the difference. </source>
        <translation>Incerteza do limiar de recrutamento. Um paciente cujo limiar fica acima do nominal não recebe força até que o integrador vença a diferença. </translation>
    </message>
    <message>
        <source>Saturation spread</source>
        <translation>Dispersão da saturação</translation>
    </message>
    <message>
        <source>Uncertainty of the recruitment saturation: a steeper or flatter curve is a higher or lower muscle gain. </source>
        <translation>Incerteza da saturação de recrutamento: uma curva mais íngreme ou mais plana é um ganho muscular maior ou menor. </translation>
    </message>
    <message>
        <source>Plateau spread</source>
        <translation>Dispersão do platô</translation>
    </message>
    <message>
        <source>Uncertainty of the plateau force: a weaker patient may not reach the setpoint at all. </source>
        <translation>Incerteza da força de platô: um paciente mais fraco pode nem alcançar a referência. </translation>
    </message>
    <message>
        <source>Threshold spread:</source>
        <translation>Dispersão do limiar:</translation>
    </message>
    <message>
        <source>Saturation spread:</source>
        <translation>Dispersão da saturação:</translation>
    </message>
    <message>
        <source>Plateau spread:</source>
        <translation>Dispersão do platô:</translation>
    </message>
    <message>
        <source>Never reaching the setpoint: %1</source>
        <translation>Nunca alcançam a referência: %1</translation>
    </message>
</context>
<context>
    <name>rehab::widgets::SessionRecovery</name>
    <message>
        <source>Cannot read the recovery file %1: %2.</source>
        <translation>Não foi possível ler o arquivo de recuperação %1: %2.</translation>
    </message>
    <message>
        <source>The recovery file %1 is too large.</source>
        <translation>O arquivo de recuperação %1 é grande demais.</translation>
    </message>
    <message>
        <source>The recovery copy cannot be written to %1: %2</source>
        <translation>A cópia de recuperação não pode ser gravada em %1: %2</translation>
    </message>
</context>
<context>
    <name>rehab::widgets::SipPuffView</name>
    <message>
        <source>Time (s)</source>
        <translation>Tempo (s)</translation>
    </message>
    <message>
        <source>Flow (sensor units)</source>
        <translation>Fluxo (unidades do sensor)</translation>
    </message>
    <message>
        <source>Shaded: where each pulse must end to count as stop, forward/left or backward/right (green: the window it matched). Red and violet bands: from the release level (threshold − hysteresis) up to the threshold; dotted: the sensor's full scale.</source>
        <translation>Sombreado: onde cada pulso deve terminar para contar como parar, frente/esquerda ou ré/direita (verde: a janela em que se encaixou). Faixas vermelha e violeta: do nível de liberação (limiar − histerese) até o limiar; pontilhado: o fundo de escala do sensor.</translation>
    </message>
    <message>
        <source>Start (s)</source>
        <translation>Início (s)</translation>
    </message>
    <message>
        <source>Length (s)</source>
        <translation>Duração (s)</translation>
    </message>
    <message>
        <source>Breath</source>
        <translation>Sopro/sucção</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>Resultado</translation>
    </message>
    <message>
        <source>Reason</source>
        <translation>Motivo</translation>
    </message>
    <message>
        <source>Decoder</source>
        <translation>Decodificador</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>The flow sensor's reading at full puff, in its own units (1 for a normalised signal).</source>
        <translation>A leitura do sensor de fluxo no sopro máximo, nas unidades dele (1 para um sinal normalizado).</translation>
    </message>
    <message>
        <source> %</source>
        <translation> %</translation>
    </message>
    <message>
        <source>A pulse starts when the flow passes this level (puff above +, sip below −).</source>
        <translation>Um pulso começa quando o fluxo passa deste nível (sopro acima de +, sucção abaixo de −).</translation>
    </message>
    <message>
        <source>A pulse ends when the flow falls this far below the threshold: a wavering breath near the threshold is not cut into pieces.</source>
        <translation>Um pulso termina quando o fluxo cai este tanto abaixo do limiar: um sopro hesitante perto do limiar não é cortado em pedaços.</translation>
    </message>
    <message>
        <source>A puff or a sip this long is stop.</source>
        <translation>Um sopro ou uma sucção com esta duração é parar.</translation>
    </message>
    <message>
        <source>A puff this long is forward, a sip this long is left.</source>
        <translation>Um sopro com esta duração é frente; uma sucção com esta duração é esquerda.</translation>
    </message>
    <message>
        <source>A puff this long is backward, a sip this long is right.</source>
        <translation>Um sopro com esta duração é ré; uma sucção com esta duração é direita.</translation>
    </message>
    <message>
        <source>How far a pulse may be shorter or longer than a window and still count.</source>
        <translation>Quanto um pulso pode ser mais curto ou mais longo que uma janela e ainda contar.</translation>
    </message>
    <message>
        <source>Dips shorter than this belong to the pulse; the command is known this long after it ends.</source>
        <translation>Quedas mais curtas que isto pertencem ao pulso; o comando é reconhecido este tempo após o fim do pulso.</translation>
    </message>
    <message>
        <source>How slowly the rest level follows sensor drift between pulses (0: no drift tracking).</source>
        <translation>Com que lentidão o nível de repouso acompanha a deriva do sensor entre pulsos (0: sem acompanhamento da deriva).</translation>
    </message>
    <message>
        <source>Full scale:</source>
        <translation>Fundo de escala:</translation>
    </message>
    <message>
        <source>Threshold (% of full scale):</source>
        <translation>Limiar (% do fundo de escala):</translation>
    </message>
    <message>
        <source>Hysteresis (% of full scale):</source>
        <translation>Histerese (% do fundo de escala):</translation>
    </message>
    <message>
        <source>Short window (stop):</source>
        <translation>Janela curta (parar):</translation>
    </message>
    <message>
        <source>Medium window (forward, left):</source>
        <translation>Janela média (frente, esquerda):</translation>
    </message>
    <message>
        <source>Long window (backward, right):</source>
        <translation>Janela longa (ré, direita):</translation>
    </message>
    <message>
        <source>Tolerance (±):</source>
        <translation>Tolerância (±):</translation>
    </message>
    <message>
        <source>Minimum gap:</source>
        <translation>Intervalo mínimo:</translation>
    </message>
    <message>
        <source>Baseline time constant:</source>
        <translation>Constante de tempo da linha de base:</translation>
    </message>
    <message>
        <source>Flow</source>
        <translation>Fluxo</translation>
    </message>
    <message>
        <source>Command sequence:</source>
        <translation>Sequência de comandos:</translation>
    </message>
    <message>
        <source>COMMAND@SECONDS, separated by commas: stop, forward, backward, left, right. Each command becomes the pulse a user makes for it (a puff for stop, forward and backward, a sip for left and right, as long as its window), starting at its time.</source>
        <translation>COMANDO@SEGUNDOS, separados por vírgulas: stop, forward, backward, left, right (parar, frente, ré, esquerda, direita). Cada comando vira o pulso que o usuário faz para ele (sopro para parar, frente e ré; sucção para esquerda e direita; com a duração da sua janela), começando no seu instante.</translation>
    </message>
    <message>
        <source>How hard the synthesized user puffs and sips, also in the live drive.</source>
        <translation>Com que força o usuário sintetizado sopra e suga, também na condução ao vivo.</translation>
    </message>
    <message>
        <source>Standard deviation of the sensor noise added to the sequence (the same noise every time).</source>
        <translation>Desvio padrão do ruído do sensor somado à sequência (o mesmo ruído toda vez).</translation>
    </message>
    <message>
        <source>Pulse height (% of full scale):</source>
        <translation>Altura do pulso (% do fundo de escala):</translation>
    </message>
    <message>
        <source>Noise (% of full scale):</source>
        <translation>Ruído (% do fundo de escala):</translation>
    </message>
    <message>
        <source>&amp;Load recording…</source>
        <translation>&amp;Carregar registro…</translation>
    </message>
    <message>
        <source>A CSV file with a time column (t_s, in seconds) and a flow column (flow, in sensor units).</source>
        <translation>Um arquivo CSV com uma coluna de tempo (t_s, em segundos) e uma coluna de fluxo (flow, em unidades do sensor).</translation>
    </message>
    <message>
        <source>Load a flow recording</source>
        <translation>Carregar um registro de fluxo</translation>
    </message>
    <message>
        <source>CSV files (*.csv *.txt);;All files (*)</source>
        <translation>Arquivos CSV (*.csv *.txt);;Todos os arquivos (*)</translation>
    </message>
    <message>
        <source>Load recording</source>
        <translation>Carregar registro</translation>
    </message>
    <message>
        <source>&amp;Save recording…</source>
        <translation>&amp;Salvar registro…</translation>
    </message>
    <message>
        <source>Save the flow shown on the timeline (t_s, flow) as CSV.</source>
        <translation>Salvar o fluxo mostrado na linha do tempo (t_s, flow) em CSV.</translation>
    </message>
    <message>
        <source>Save the flow recording</source>
        <translation>Salvar o registro de fluxo</translation>
    </message>
    <message>
        <source>flow.csv</source>
        <translation>fluxo.csv</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>Arquivos CSV (*.csv)</translation>
    </message>
    <message>
        <source>Save recording</source>
        <translation>Salvar registro</translation>
    </message>
    <message>
        <source>L&amp;ive keyboard drive</source>
        <translation>Condução ao v&amp;ivo pelo teclado</translation>
    </message>
    <message>
        <source>Record the flow from the keyboard in real time, decoded as it goes.</source>
        <translation>Registrar o fluxo pelo teclado em tempo real, decodificado à medida que chega.</translation>
    </message>
    <message>
        <source>Hold ↑ or P to puff, ↓ or S to sip</source>
        <translation>Segure ↑ ou P para soprar, ↓ ou S para sugar</translation>
    </message>
    <message>
        <source>&amp;Play</source>
        <translation>&amp;Reproduzir</translation>
    </message>
    <message>
        <source>The time on the floor plan.</source>
        <translation>O instante mostrado na planta.</translation>
    </message>
    <message>
        <source>1×</source>
        <translation>1×</translation>
    </message>
    <message>
        <source>2×</source>
        <translation>2×</translation>
    </message>
    <message>
        <source>4×</source>
        <translation>4×</translation>
    </message>
    <message>
        <source>Playback speed</source>
        <translation>Velocidade de reprodução</translation>
    </message>
    <message>
        <source>Not applied: %1</source>
        <translation>Não aplicado: %1</translation>
    </message>
    <message>
        <source>Source: the command sequence</source>
        <translation>Fonte: a sequência de comandos</translation>
    </message>
    <message>
        <source>Source: the recording %1</source>
        <translation>Fonte: o registro %1</translation>
    </message>
    <message>
        <source>No trajectory: %1</source>
        <translation>Sem trajetória: %1</translation>
    </message>
    <message>
        <source>Full scale (±)</source>
        <translation>Fundo de escala (±)</translation>
    </message>
    <message>
        <source>Full scale (sip)</source>
        <translation>Fundo de escala (sucção)</translation>
    </message>
    <message>
        <source>Sip: release level to threshold</source>
        <translation>Sucção: do nível de liberação ao limiar</translation>
    </message>
    <message>
        <source>Release level to threshold</source>
        <translation>Liberação até o limiar</translation>
    </message>
    <message>
        <source>✗ rejected</source>
        <translation>✗ rejeitado</translation>
    </message>
    <message>
        <source>Decoded (when known)</source>
        <translation>Decodificado (quando reconhecido)</translation>
    </message>
    <message>
        <source>Rejected pulses (end)</source>
        <translation>Pulsos rejeitados (fim)</translation>
    </message>
    <message>
        <source>known at %1 s</source>
        <translation>reconhecido em %1 s</translation>
    </message>
    <message>
        <source>rejected</source>
        <translation>rejeitado</translation>
    </message>
    <message>
        <source>puff</source>
        <translation>sopro</translation>
    </message>
    <message>
        <source>sip</source>
        <translation>sucção</translation>
    </message>
    <message>
        <source>Commands decoded: %1; pulses rejected: %2</source>
        <translation>Comandos decodificados: %1; pulsos rejeitados: %2</translation>
    </message>
    <message>
        <source>The chair ends at x = %1 m, y = %2 m, heading %3°, after %4 m of path.</source>
        <translation>A cadeira termina em x = %1 m, y = %2 m, orientação %3°, após %4 m de percurso.</translation>
    </message>
    <message>
        <source>No trajectory.</source>
        <translation>Sem trajetória.</translation>
    </message>
    <message>
        <source>none yet</source>
        <translation>nenhum ainda</translation>
    </message>
    <message>
        <source>t = %1 s   V = %2 m/s   W = %3 rad/s   command: %4</source>
        <translation>t = %1 s   V = %2 m/s   W = %3 rad/s   comando: %4</translation>
    </message>
    <message>
        <source>&amp;Pause</source>
        <translation>&amp;Pausar</translation>
    </message>
    <message>
        <source>There is no flow to save yet: enter a sequence, load a recording or drive live.</source>
        <translation>Ainda não há fluxo para salvar: digite uma sequência, carregue um registro ou conduza ao vivo.</translation>
    </message>
    <message>
        <source>of the live drive</source>
        <translation>da condução ao vivo</translation>
    </message>
    <message>
        <source>Source: live keyboard drive, %1 s recorded</source>
        <translation>Fonte: condução ao vivo pelo teclado, %1 s registrados</translation>
    </message>
    <message>
        <source>Puffing…</source>
        <translation>Soprando…</translation>
    </message>
    <message>
        <source>Sipping…</source>
        <translation>Sugando…</translation>
    </message>
    <message>
        <source>Pulse height (% of full scale)</source>
        <translation>Altura do pulso (% do fundo de escala)</translation>
    </message>
    <message>
        <source>Noise (% of full scale)</source>
        <translation>Ruído (% do fundo de escala)</translation>
    </message>
    <message>
        <source>%1 Not used: the sequence keeps the last valid value.</source>
        <translation>%1 Não usado: a sequência mantém o último valor válido.</translation>
    </message>
    <message>
        <source>%1 Not used: the decoder keeps the last valid value.</source>
        <translation>%1 Não usado: o decodificador mantém o último valor válido.</translation>
    </message>
</context>
<context>
    <name>rehab::widgets::SpecPanel</name>
    <message>
        <source> bits</source>
        <translation> bits</translation>
    </message>
    <message>
        <source>Specifications of the digital PID</source>
        <translation>Especificações do controlador digital PID</translation>
    </message>
    <message>
        <source> MHz</source>
        <translation> MHz</translation>
    </message>
    <message>
        <source>Clock of the microcontroller, 0.001 to 1000 MHz (the PIC18F4520 board: 40 MHz).</source>
        <translation>Frequência do microcontrolador, de 0,001 a 1000 MHz (a placa do PIC18F4520: 40 MHz).</translation>
    </message>
    <message>
        <source>&amp;Clock:</source>
        <translation>&amp;Frequência:</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>Sampling time Ts of the controller, up to 10 s (thesis: 0.001 s).</source>
        <translation>Tempo de amostragem Ts do controlador, até 10 s (dissertação: 0,001 s).</translation>
    </message>
    <message>
        <source>Sampling &amp;time Ts:</source>
        <translation>&amp;Tempo de amostragem Ts:</translation>
    </message>
    <message>
        <source>Settling time the design aims at (thesis: 3 or 4 s).</source>
        <translation>Tempo de estabelecimento que o projeto busca (dissertação: 3 ou 4 s).</translation>
    </message>
    <message>
        <source>Desired &amp;settling time:</source>
        <translation>Tempo de e&amp;stabelecimento desejado:</translation>
    </message>
    <message>
        <source>z-plane: the EENM-PID program's design, the PID's zeros cancel the muscle's poles. Analog: the closed loop's poles are placed at (s + αω)(s² + 2ξωs + ω²).</source>
        <translation>Plano z: o projeto do programa EENM-PID, os zeros do PID cancelam os polos do músculo. Analógico: os polos da malha fechada são alocados em (s + αω)(s² + 2ξωs + ω²).</translation>
    </message>
    <message>
        <source>&amp;Method:</source>
        <translation>&amp;Método:</translation>
    </message>
    <message>
        <source>z-plane: damping factor ψ of the EENM-PID program (1 in the thesis), 0.01 to 10.</source>
        <translation>Plano z: fator de amortecimento ψ do programa EENM-PID (1 na dissertação), de 0,01 a 10.</translation>
    </message>
    <message>
        <source>ψ (z-plane):</source>
        <translation>ψ (plano z):</translation>
    </message>
    <message>
        <source> %</source>
        <translation> %</translation>
    </message>
    <message>
        <source>Analog: overshoot allowed, 0 to 99 %; gives the damping ξ of the closed loop.</source>
        <translation>Analógico: sobressinal permitido, de 0 a 99 %; define o amortecimento ξ da malha fechada.</translation>
    </message>
    <message>
        <source>Overshoot (analog):</source>
        <translation>Sobressinal (analógico):</translation>
    </message>
    <message>
        <source>Analog: weight α of the third pole (s + αω), 0.01 to 1000.</source>
        <translation>Analógico: peso α do terceiro polo (s + αω), de 0,01 a 1000.</translation>
    </message>
    <message>
        <source>α (analog):</source>
        <translation>α (analógico):</translation>
    </message>
    <message>
        <source>Output precision wanted, as a percentage of the setpoint; sizes the converters (thesis: 1 %).</source>
        <translation>Precisão desejada na saída, em porcentagem da referência; dimensiona os conversores (dissertação: 1 %).</translation>
    </message>
    <message>
        <source>&amp;Precision:</source>
        <translation>P&amp;recisão:</translation>
    </message>
    <message>
        <source>Simulation</source>
        <translation>Simulação</translation>
    </message>
    <message>
        <source>Ideal (as the design assumes)</source>
        <translation>Ideal (como o projeto supõe)</translation>
    </message>
    <message>
        <source>Firmware (PIC18F4520 as programmed)</source>
        <translation>Firmware (PIC18F4520 como programado)</translation>
    </message>
    <message>
        <source>Custom</source>
        <translation>Personalizado</translation>
    </message>
    <message>
        <source>Ideal: no converters, double precision, derivative on the error. Firmware: the 10-bit converters, 32-bit float, derivative on the measurement, the gains as the firmware reads them and the timer's real period.</source>
        <translation>Ideal: sem conversores, precisão dupla, derivada sobre o erro. Firmware: os conversores de 10 bits, float de 32 bits, derivada sobre a medição, os ganhos como o firmware os lê e o período real do timer.</translation>
    </message>
    <message>
        <source>Pr&amp;eset:</source>
        <translation>Pr&amp;edefinição:</translation>
    </message>
    <message>
        <source>Simulated time, 0.01 to 1000 s.</source>
        <translation>Tempo simulado, de 0,01 a 1000 s.</translation>
    </message>
    <message>
        <source>&amp;Duration:</source>
        <translation>&amp;Duração:</translation>
    </message>
    <message>
        <source> V</source>
        <translation> V</translation>
    </message>
    <message>
        <source>Step of the reference, in volts of the force signal (1 V in the thesis).</source>
        <translation>Degrau da referência, em volts do sinal de força (1 V na dissertação).</translation>
    </message>
    <message>
        <source>Set&amp;point:</source>
        <translation>Re&amp;ferência:</translation>
    </message>
    <message>
        <source>The z-plane design assumes the derivative on the error; the firmware takes it on the measurement, which avoids the kick at the step.</source>
        <translation>O projeto no plano z supõe a derivada sobre o erro; o firmware a calcula sobre a medição, o que evita o pico no degrau.</translation>
    </message>
    <message>
        <source>Deri&amp;vative:</source>
        <translation>Deri&amp;vada:</translation>
    </message>
    <message>
        <source>Number format of the controller's computations.</source>
        <translation>Formato numérico dos cálculos do controlador.</translation>
    </message>
    <message>
        <source>&amp;Arithmetic:</source>
        <translation>&amp;Aritmética:</translation>
    </message>
    <message>
        <source>Gains as the firmware reads them (5 digits)</source>
        <translation>Ganhos como o firmware os lê (5 dígitos)</translation>
    </message>
    <message>
        <source>Round Ts and the gains to the 11 characters sent to the stimulator.</source>
        <translation>Arredonda Ts e os ganhos para os 11 caracteres enviados ao estimulador.</translation>
    </message>
    <message>
        <source>Sample at the timer's real period</source>
        <translation>Amostrar no período real do timer</translation>
    </message>
    <message>
        <source>Run the muscle at the period Timer 0 really produces, which may differ from Ts.</source>
        <translation>Simula o músculo no período que o Timer 0 realmente produz, que pode diferir de Ts.</translation>
    </message>
    <message>
        <source>A/D</source>
        <translation>A/D</translation>
    </message>
    <message>
        <source>Simulate the A/D converter that reads the force sensor.</source>
        <translation>Simula o conversor A/D que lê o sensor de força.</translation>
    </message>
    <message>
        <source>A/D resolution, 1 to 24 bits (PIC18F4520: 10).</source>
        <translation>Resolução do A/D, de 1 a 24 bits (PIC18F4520: 10).</translation>
    </message>
    <message>
        <source>Lowest voltage the A/D reads.</source>
        <translation>Menor tensão que o A/D lê.</translation>
    </message>
    <message>
        <source>Highest voltage the A/D reads.</source>
        <translation>Maior tensão que o A/D lê.</translation>
    </message>
    <message>
        <source>D/A</source>
        <translation>D/A</translation>
    </message>
    <message>
        <source>Simulate the D/A converter that drives the stimulator.</source>
        <translation>Simula o conversor D/A que aciona o estimulador.</translation>
    </message>
    <message>
        <source>D/A resolution, 1 to 24 bits (the board: 10).</source>
        <translation>Resolução do D/A, de 1 a 24 bits (a placa: 10).</translation>
    </message>
    <message>
        <source>Lowest voltage of the D/A output.</source>
        <translation>Menor tensão da saída do D/A.</translation>
    </message>
    <message>
        <source>Highest voltage of the D/A output.</source>
        <translation>Maior tensão da saída do D/A.</translation>
    </message>
    <message>
        <source>Converters:</source>
        <translation>Conversores:</translation>
    </message>
    <message>
        <source>What the D/A does with a value beyond its range. The firmware does not clamp: the code wraps around and the output jumps.</source>
        <translation>O que o D/A faz com um valor fora da sua faixa. O firmware não limita: o código dá a volta e a saída salta.</translation>
    </message>
    <message>
        <source>D/A out of range:</source>
        <translation>D/A fora da faixa:</translation>
    </message>
    <message>
        <source>Settling band for the settling time, 0.1 to 20 % of the final value (2 % by default; the thesis quotes 1 %).</source>
        <translation>Faixa de estabelecimento para o tempo de estabelecimento, de 0,1 a 20 % do valor final (2 % por padrão; a dissertação usa 1 %).</translation>
    </message>
    <message>
        <source>Settling &amp;band:</source>
        <translation>&amp;Faixa de estabelecimento:</translation>
    </message>
    <message>
        <source>A/D resolution</source>
        <translation>Resolução do A/D</translation>
    </message>
    <message>
        <source>A/D lowest voltage</source>
        <translation>Tensão mínima do A/D</translation>
    </message>
    <message>
        <source>A/D highest voltage</source>
        <translation>Tensão máxima do A/D</translation>
    </message>
    <message>
        <source>D/A resolution</source>
        <translation>Resolução do D/A</translation>
    </message>
    <message>
        <source>D/A lowest voltage</source>
        <translation>Tensão mínima do D/A</translation>
    </message>
    <message>
        <source>D/A highest voltage</source>
        <translation>Tensão máxima do D/A</translation>
    </message>
</context>
<context>
    <name>rehab::widgets::SpeedLoopView</name>
    <message>
        <source>P</source>
        <translation>P</translation>
    </message>
    <message>
        <source>PI</source>
        <translation>PI</translation>
    </message>
    <message>
        <source>PID</source>
        <translation>PID</translation>
    </message>
    <message>
        <source>The controller the DSP runs for this motor's speed loop.</source>
        <translation>O controlador que o DSP executa na malha de velocidade deste motor.</translation>
    </message>
    <message>
        <source>Proportional gain: volts per rad/s of speed error.</source>
        <translation>Ganho proporcional: volts por rad/s de erro de velocidade.</translation>
    </message>
    <message>
        <source>Integral gain: volts per rad of accumulated speed error.</source>
        <translation>Ganho integral: volts por rad de erro de velocidade acumulado.</translation>
    </message>
    <message>
        <source>Derivative gain (on the measured speed): volts per rad/s².</source>
        <translation>Ganho derivativo (sobre a velocidade medida): volts por rad/s².</translation>
    </message>
    <message>
        <source> ms</source>
        <translation> ms</translation>
    </message>
    <message>
        <source>The speed loop's sampling period on the DSP (the paper uses 1 ms).</source>
        <translation>O período de amostragem da malha de velocidade no DSP (o artigo usa 1 ms).</translation>
    </message>
    <message>
        <source>Controller</source>
        <translation>Controlador</translation>
    </message>
    <message>
        <source>Kp</source>
        <translation>Kp</translation>
    </message>
    <message>
        <source>Ki</source>
        <translation>Ki</translation>
    </message>
    <message>
        <source>Kd</source>
        <translation>Kd</translation>
    </message>
    <message>
        <source>Sampling period Ts</source>
        <translation>Período de amostragem Ts</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>The settling time (2 %) the design aims for.</source>
        <translation>O tempo de estabelecimento (2 %) que o projeto busca.</translation>
    </message>
    <message>
        <source>The damping ratio of the designed closed loop (1: no overshoot; 0.7: a little).</source>
        <translation>O coeficiente de amortecimento da malha fechada projetada (1: sem sobressinal; 0,7: um pouco).</translation>
    </message>
    <message>
        <source>Design gains</source>
        <translation>Projetar ganhos</translation>
    </message>
    <message>
        <source>Place the closed-loop poles of the PI/PID loop on this motor's model for the settling time and damping above (Kd is kept).</source>
        <translation>Aloca os polos de malha fechada do PI/PID sobre o modelo deste motor para o tempo de estabelecimento e o amortecimento acima (Kd é mantido).</translation>
    </message>
    <message>
        <source>Settling time</source>
        <translation>Tempo de estabelecimento</translation>
    </message>
    <message>
        <source>Damping</source>
        <translation>Amortecimento</translation>
    </message>
    <message>
        <source>The exact stable Kp intervals at the other gains (Routh for the continuous loop, the bilinear map and Routh for the digital loop).</source>
        <translation>Os intervalos exatos de Kp estável com os outros ganhos fixos (Routh para a malha contínua; a transformação bilinear e Routh para a malha digital).</translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation>Tempo (s)</translation>
    </message>
    <message>
        <source>Shaft speed (rad/s)</source>
        <translation>Velocidade (rad/s)</translation>
    </message>
    <message>
        <source>Voltage (V)</source>
        <translation>Tensão (V)</translation>
    </message>
    <message>
        <source>Overshoot</source>
        <translation>Sobressinal</translation>
    </message>
    <message>
        <source>From the first crossing of 10 % to the first crossing of 90 % of the final speed.</source>
        <translation>Da primeira passagem por 10 % à primeira passagem por 90 % da velocidade final.</translation>
    </message>
    <message>
        <source>From the step until the speed stays within 2 % of its final value.</source>
        <translation>Do degrau até a velocidade ficar dentro de 2 % do seu valor final.</translation>
    </message>
    <message>
        <source>How far the peak goes past the final speed, in % of the step.</source>
        <translation>Quanto o pico passa da velocidade final, em % do degrau.</translation>
    </message>
    <message>
        <source>The reference minus the speed at the end of the record.</source>
        <translation>A referência menos a velocidade no fim do registro.</translation>
    </message>
    <message>
        <source>How long the controller asked for more than the PWM limit.</source>
        <translation>Por quanto tempo o controlador pediu mais que o limite do PWM.</translation>
    </message>
    <message>
        <source>Designed for ωn = %1 rad/s, ζ = %2.</source>
        <translation>Projetado para ωn = %1 rad/s, ζ = %2.</translation>
    </message>
    <message>
        <source>%1 / (s + %2)</source>
        <translation>%1 / (s + %2)</translation>
    </message>
    <message>
        <source>Left motor: %1</source>
        <translation>Motor esquerdo: %1</translation>
    </message>
    <message>
        <source>Right motor: %1</source>
        <translation>Motor direito: %1</translation>
    </message>
    <message>
        <source>Stable, continuous</source>
        <translation>Estável, contínua</translation>
    </message>
    <message>
        <source>Stable, digital at Ts = %1 ms</source>
        <translation>Estável, digital com Ts = %1 ms</translation>
    </message>
    <message>
        <source>Stable Kp of the P controller</source>
        <translation>Kp estável do controlador P</translation>
    </message>
    <message>
        <source>Stability region at Kd = %1</source>
        <translation>Região de estabilidade com Kd = %1</translation>
    </message>
    <message>
        <source>Stability region of the PI controller</source>
        <translation>Região de estabilidade do controlador PI</translation>
    </message>
    <message>
        <source>none</source>
        <translation>nenhum</translation>
    </message>
    <message>
        <source>%1 &lt; Kp &lt; %2</source>
        <translation>%1 &lt; Kp &lt; %2</translation>
    </message>
    <message>
        <source>Kp &gt; %1</source>
        <translation>Kp &gt; %1</translation>
    </message>
    <message>
        <source>Kp &lt; %1</source>
        <translation>Kp &lt; %1</translation>
    </message>
    <message>
        <source>any Kp</source>
        <translation>qualquer Kp</translation>
    </message>
    <message>
        <source>no Kp makes this loop stable</source>
        <translation>nenhum Kp torna esta malha estável</translation>
    </message>
    <message>
        <source>between %1 and %2</source>
        <translation>entre %1 e %2</translation>
    </message>
    <message>
        <source>above %1</source>
        <translation>acima de %1</translation>
    </message>
    <message>
        <source>below %1</source>
        <translation>abaixo de %1</translation>
    </message>
    <message>
        <source>Kp must be %1</source>
        <translation>Kp deve estar %1</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>n/a</source>
        <translation>n/d</translation>
    </message>
    <message>
        <source>The step response is not shown: this loop would run away. Drag the marker into the dark blue region or type a Kp in that range. The chair keeps the gains you chose until you change them.</source>
        <translation>A resposta ao degrau não é mostrada: esta malha divergiria. Arraste o marcador para a região azul-escura ou digite um Kp nessa faixa. A cadeira mantém os ganhos que você escolheu até você mudá-los.</translation>
    </message>
    <message>
        <source>Reference</source>
        <translation>Referência</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Velocidade</translation>
    </message>
    <message>
        <source>Voltage</source>
        <translation>Tensão</translation>
    </message>
    <message>
        <source>PWM limit</source>
        <translation>Limite do PWM</translation>
    </message>
    <message>
        <source>not within %1 s</source>
        <translation>não em %1 s</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <source>%1 rad/s</source>
        <translation>%1 rad/s</translation>
    </message>
    <message>
        <source>Rise (10-90 %)</source>
        <translation>Subida (10-90 %)</translation>
    </message>
    <message>
        <source>Settling (2 %)</source>
        <translation>Estabelecimento (2 %)</translation>
    </message>
    <message>
        <source>Steady-state error</source>
        <translation>Erro em regime permanente</translation>
    </message>
    <message>
        <source>At PWM limit</source>
        <translation>No limite do PWM</translation>
    </message>
    <message>
        <source>%1 or %2</source>
        <translation>%1 ou %2</translation>
    </message>
    <message>
        <source>%1, or %2</source>
        <translation>%1, ou %2</translation>
    </message>
    <message>
        <source>for Ki = %1</source>
        <translation>para Ki = %1</translation>
    </message>
    <message>
        <source>for Ki = %1 and Kd = %2</source>
        <translation>para Ki = %1 e Kd = %2</translation>
    </message>
    <message>
        <source>Stable Kp</source>
        <translation>Kp estável</translation>
    </message>
    <message>
        <source>Stable Kp %1</source>
        <translation>Kp estável %1</translation>
    </message>
    <message>
        <source>continuous: %1</source>
        <translation>contínua: %1</translation>
    </message>
    <message>
        <source>digital at Ts = %1 ms: %2</source>
        <translation>digital com Ts = %1 ms: %2</translation>
    </message>
    <message>
        <source>Unstable: %1.</source>
        <translation>Instável: %1.</translation>
    </message>
    <message>
        <source>Unstable: %1 %2.</source>
        <translation>Instável: %1 %2.</translation>
    </message>
    <message>
        <source>Unstable as sampled at Ts = %1 ms (only the continuous loop would be stable): %2.</source>
        <translation>Instável quando amostrada com Ts = %1 ms (só a malha contínua seria estável): %2.</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <source>%1 of the left motor</source>
        <translation>%1 do motor esquerdo</translation>
    </message>
    <message>
        <source>%1 of the right motor</source>
        <translation>%1 do motor direito</translation>
    </message>
    <message>
        <source>%1 Not used: the loop keeps the last valid value.</source>
        <translation>%1 Não usado: a malha mantém o último valor válido.</translation>
    </message>
    <message>
        <source>Not designed: %1</source>
        <translation>Não projetado: %1</translation>
    </message>
    <message>
        <source> µs</source>
        <translation> µs</translation>
    </message>
    <message>
        <source>The DSP's computation time: the voltage computed from a sample reaches the motor this long after it (0 to 10 sampling periods). The step and the margins use it.</source>
        <translation>O tempo de computação do DSP: a tensão calculada a partir de uma amostra chega ao motor este tempo depois dela (0 a 10 períodos de amostragem). O degrau e as margens o utilizam.</translation>
    </message>
    <message>
        <source>Computation delay</source>
        <translation>Atraso de computação</translation>
    </message>
    <message>
        <source>Unstable with the computation delay of %1 µs: closed-loop poles on or outside the unit circle: %2.</source>
        <translation>Instável com o atraso de computação de %1 µs: polos de malha fechada sobre ou fora do círculo unitário: %2.</translation>
    </message>
    <message>
        <source>The step response is not shown: this loop would run away. Lower Kp, or shorten the computation delay. The chair keeps the gains you chose until you change them.</source>
        <translation>A resposta ao degrau não é mostrada: esta malha divergiria. Diminua Kp ou encurte o atraso de computação. A cadeira mantém os ganhos escolhidos até que você os altere.</translation>
    </message>
    <message>
        <source> %</source>
        <translation> %</translation>
    </message>
    <message>
        <source>How far the motor gain K (rad/s per volt) of the motors in the family may lie from this motor's: another motor of the same type, a worn one, a different load.</source>
        <translation>Quanto o ganho K (rad/s por volt) dos motores da família pode se afastar do deste motor: outro motor do mesmo tipo, um motor gasto, outra carga.</translation>
    </message>
    <message>
        <source>How far the time constant T of the motors in the family may lie from this motor's (more inertia: a heavier user, a longer T).</source>
        <translation>Quanto a constante de tempo T dos motores da família pode se afastar da deste motor (mais inércia: um usuário mais pesado, um T maior).</translation>
    </message>
    <message>
        <source>How many motors the envelope is drawn from: this one and motors drawn at random (seed 1) within the spreads above, each under the same digital loop.</source>
        <translation>De quantos motores a envoltória é traçada: este e motores sorteados (semente 1) dentro das dispersões acima, cada um sob a mesma malha digital.</translation>
    </message>
    <message>
        <source>Motor gain K ±</source>
        <translation>Ganho do motor K ±</translation>
    </message>
    <message>
        <source>Time constant T ±</source>
        <translation>Constante de tempo T ±</translation>
    </message>
    <message>
        <source>Motors in the family</source>
        <translation>Motores na família</translation>
    </message>
    <message>
        <source>Envelope of the last gains (recomputing)</source>
        <translation>Envoltória dos últimos ganhos (recalculando)</translation>
    </message>
    <message>
        <source>Envelope of %1 motors (min .. max)</source>
        <translation>Envoltória de %1 motores (mín. .. máx.)</translation>
    </message>
    <message>
        <source>Envelope not computed: %1</source>
        <translation>Envoltória não calculada: %1</translation>
    </message>
    <message>
        <source>Envelope: recomputing for the new values (the grey band is of the last ones)…</source>
        <translation>Envoltória: recalculando para os novos valores (a faixa cinza é dos anteriores)…</translation>
    </message>
    <message>
        <source>Envelope: simulating the first %1 motors, then all %2…</source>
        <translation>Envoltória: simulando os primeiros %1 motores, depois todos os %2…</translation>
    </message>
    <message>
        <source>Envelope: simulating %1 motors…</source>
        <translation>Envoltória: simulando %1 motores…</translation>
    </message>
    <message>
        <source>Shaded band: the envelope of the first %1 motors (simulated in %2 ms); simulating all %3…</source>
        <translation>Faixa sombreada: a envoltória dos primeiros %1 motores (simulados em %2 ms); simulando todos os %3…</translation>
    </message>
    <message>
        <source>Shaded band: the envelope of %1 motors, K ± %2 % and T ± %3 % (simulated in %4 ms).</source>
        <translation>Faixa sombreada: a envoltória de %1 motores, K ± %2 % e T ± %3 % (simulados em %4 ms).</translation>
    </message>
    <message>
        <source>Worst settling (2 %): %1; worst overshoot: %2.</source>
        <translation>Pior tempo de estabelecimento (2 %): %1; pior sobressinal: %2.</translation>
    </message>
    <message>
        <source>%1 not settled within %2 s.</source>
        <translation>%1 não estabelecidos em %2 s.</translation>
    </message>
    <message>
        <source>%1 of %2 motors make this loop unstable; the band shows the stable ones only.</source>
        <translation>%1 de %2 motores tornam esta malha instável; a faixa mostra apenas os estáveis.</translation>
    </message>
</context>
<context>
    <name>rehab::widgets::StimulationView</name>
    <message>
        <source>Recruitment curve</source>
        <translation>Curva de recrutamento</translation>
    </message>
    <message>
        <source>Threshold and saturation</source>
        <translation>Limiar e saturação</translation>
    </message>
    <message>
        <source>Force, linearized</source>
        <translation>Força, linearizada</translation>
    </message>
    <message>
        <source>Force, without linearization</source>
        <translation>Força, sem linearização</translation>
    </message>
    <message>
        <source>Setpoint</source>
        <translation>Referência</translation>
    </message>
    <message>
        <source>Pulse width</source>
        <translation>Largura de pulso</translation>
    </message>
    <message>
        <source>Amplitude (current)</source>
        <translation>Amplitude (corrente)</translation>
    </message>
    <message>
        <source>Frequency</source>
        <translation>Frequência</translation>
    </message>
    <message>
        <source>The pulse parameter the controller's D/A voltage (0 to 0.1 V) sets; the other two stay fixed.</source>
        <translation>O parâmetro do pulso que a tensão do D/A do controlador (0 a 0,1 V) define; os outros dois ficam fixos.</translation>
    </message>
    <message>
        <source>Modulation:</source>
        <translation>Modulação:</translation>
    </message>
    <message>
        <source> µs</source>
        <translation> µs</translation>
    </message>
    <message>
        <source>Pulse width:</source>
        <translation>Largura de pulso:</translation>
    </message>
    <message>
        <source>Per phase, when the pulse width is not modulated.</source>
        <translation>Por fase, quando a largura de pulso não é modulada.</translation>
    </message>
    <message>
        <source> mA</source>
        <translation> mA</translation>
    </message>
    <message>
        <source>Current:</source>
        <translation>Corrente:</translation>
    </message>
    <message>
        <source>When the current is not modulated; the recruitment curve's pulse widths are at this current.</source>
        <translation>Quando a corrente não é modulada; as larguras de pulso da curva de recrutamento são a esta corrente.</translation>
    </message>
    <message>
        <source> Hz</source>
        <translation> Hz</translation>
    </message>
    <message>
        <source>Frequency:</source>
        <translation>Frequência:</translation>
    </message>
    <message>
        <source>The pulse rate when it is not modulated; the muscle model's nominal rate.</source>
        <translation>A taxa de pulsos quando não é modulada; a taxa nominal do modelo do músculo.</translation>
    </message>
    <message>
        <source>Piecewise linear</source>
        <translation>Linear por partes</translation>
    </message>
    <message>
        <source>Sigmoid</source>
        <translation>Sigmoide</translation>
    </message>
    <message>
        <source>Recruitment curve:</source>
        <translation>Curva de recrutamento:</translation>
    </message>
    <message>
        <source>Threshold:</source>
        <translation>Limiar:</translation>
    </message>
    <message>
        <source>Saturation:</source>
        <translation>Saturação:</translation>
    </message>
    <message>
        <source> N</source>
        <translation> N</translation>
    </message>
    <message>
        <source>Plateau force:</source>
        <translation>Força de platô:</translation>
    </message>
    <message>
        <source>The force at full recruitment.</source>
        <translation>A força com recrutamento completo.</translation>
    </message>
    <message>
        <source>Linearize (inverse of the recruitment curve)</source>
        <translation>Linearizar (inversa da curva de recrutamento)</translation>
    </message>
    <message>
        <source>The controller's output passes through the inverse of the recruitment curve, so that the PID designed on the linear model sees a linear plant again.</source>
        <translation>A saída do controlador passa pela inversa da curva de recrutamento, para que o PID projetado no modelo linear volte a ver uma planta linear.</translation>
    </message>
    <message>
        <source>Safety envelope (the patient's limits)</source>
        <translation>Envelope de segurança (os limites do paciente)</translation>
    </message>
    <message>
        <source>Largest pulse width:</source>
        <translation>Maior largura de pulso:</translation>
    </message>
    <message>
        <source>Largest current:</source>
        <translation>Maior corrente:</translation>
    </message>
    <message>
        <source>Largest frequency:</source>
        <translation>Maior frequência:</translation>
    </message>
    <message>
        <source> µC</source>
        <translation> µC</translation>
    </message>
    <message>
        <source>Largest charge per phase:</source>
        <translation>Maior carga por fase:</translation>
    </message>
    <message>
        <source>Q = I × PW</source>
        <translation>Q = I × PW</translation>
    </message>
    <message>
        <source> cm²</source>
        <translation> cm²</translation>
    </message>
    <message>
        <source>Electrode area:</source>
        <translation>Área do eletrodo:</translation>
    </message>
    <message>
        <source> µC/cm²</source>
        <translation> µC/cm²</translation>
    </message>
    <message>
        <source>Largest charge density:</source>
        <translation>Maior densidade de carga:</translation>
    </message>
    <message>
        <source>Charge per phase over the electrode area.</source>
        <translation>Carga por fase dividida pela área do eletrodo.</translation>
    </message>
    <message>
        <source> mJ</source>
        <translation> mJ</translation>
    </message>
    <message>
        <source>Largest energy per pulse:</source>
        <translation>Maior energia por pulso:</translation>
    </message>
    <message>
        <source>Into 500 Ω; IEC 60601-2-10 allows at most 300 mJ.</source>
        <translation>Em 500 Ω; a IEC 60601-2-10 permite no máximo 300 mJ.</translation>
    </message>
    <message>
        <source>Largest step per pulse:</source>
        <translation>Maior passo por pulso:</translation>
    </message>
    <message>
        <source>Slew limit of the pulse width (in pulse width modulation); a step becomes a ramp. The stop is never rate-limited.</source>
        <translation>Limite de variação da largura de pulso (na modulação por largura de pulso); um degrau vira uma rampa. A parada nunca tem a taxa limitada.</translation>
    </message>
    <message>
        <source>Clinician's name</source>
        <translation>Nome do profissional</translation>
    </message>
    <message>
        <source>Set by:</source>
        <translation>Definido por:</translation>
    </message>
    <message>
        <source>Envelope limit</source>
        <translation>Limite do envelope</translation>
    </message>
    <message>
        <source>Largest pulse</source>
        <translation>Maior pulso</translation>
    </message>
    <message>
        <source>Limit value</source>
        <translation>Valor do limite</translation>
    </message>
    <message>
        <source>Margin</source>
        <translation>Margem</translation>
    </message>
    <message>
        <source>Margin %</source>
        <translation>Margem %</translation>
    </message>
    <message>
        <source>Pulse width [µs]</source>
        <translation>Largura de pulso [µs]</translation>
    </message>
    <message>
        <source>Force [N]</source>
        <translation>Força [N]</translation>
    </message>
    <message>
        <source>Time [s]</source>
        <translation>Tempo [s]</translation>
    </message>
    <message>
        <source>limits set by: (not entered)</source>
        <translation>limites definidos por: (não informado)</translation>
    </message>
    <message>
        <source>limits set by %1</source>
        <translation>limites definidos por %1</translation>
    </message>
    <message>
        <source>Refused: the stimulator's largest pulse is outside the safety envelope. Nothing is clamped.</source>
        <translation>Recusado: o maior pulso do estimulador está fora do envelope de segurança. Nada é limitado em silêncio.</translation>
    </message>
    <message>
        <source>Within the safety envelope: every pulse the law makes is inside every limit.</source>
        <translation>Dentro do envelope de segurança: todo pulso que a lei gera está dentro de todos os limites.</translation>
    </message>
    <message>
        <source>Current [mA]</source>
        <translation>Corrente [mA]</translation>
    </message>
    <message>
        <source>Frequency [Hz]</source>
        <translation>Frequência [Hz]</translation>
    </message>
    <message>
        <source>Pulses (%1 delivered)</source>
        <translation>Pulsos (%1 aplicados)</translation>
    </message>
    <message>
        <source>Threshold</source>
        <translation>Limiar</translation>
    </message>
    <message>
        <source>No simulation: the stimulation is refused or cannot run.</source>
        <translation>Sem simulação: a estimulação foi recusada ou não pode ser executada.</translation>
    </message>
    <message>
        <source>No pulses.</source>
        <translation>Nenhum pulso.</translation>
    </message>
    <message>
        <source>No force below this charge per phase (100 µs at 40 mA is only a typical figure: identify the patient's).</source>
        <translation>Nenhuma força abaixo desta carga por fase (100 µs a 40 mA é só um valor típico: identifique a do paciente).</translation>
    </message>
    <message>
        <source>The plateau force above this charge per phase.</source>
        <translation>A força de platô acima desta carga por fase.</translation>
    </message>
    <message>
        <source>Not checked: these entries cannot be used. %1</source>
        <translation>Não verificado: estes valores não podem ser usados. %1</translation>
    </message>
    <message>
        <source>Threshold %1 µs and saturation %2 µs at the fixed current of %3 mA.</source>
        <translation>Limiar de %1 µs e saturação de %2 µs na corrente fixa de %3 mA.</translation>
    </message>
    <message>
        <source>the stimulator's shortest pulse width</source>
        <translation>a menor largura de pulso do estimulador</translation>
    </message>
    <message>
        <source>the stimulator's longest pulse width</source>
        <translation>a maior largura de pulso do estimulador</translation>
    </message>
    <message>
        <source>the safety envelope's largest pulse width</source>
        <translation>a maior largura de pulso do envelope de segurança</translation>
    </message>
    <message>
        <source>the stimulator's smallest current</source>
        <translation>a menor corrente do estimulador</translation>
    </message>
    <message>
        <source>the stimulator's largest current</source>
        <translation>a maior corrente do estimulador</translation>
    </message>
    <message>
        <source>the safety envelope's largest current</source>
        <translation>a maior corrente do envelope de segurança</translation>
    </message>
    <message>
        <source>the stimulator's lowest frequency</source>
        <translation>a menor frequência do estimulador</translation>
    </message>
    <message>
        <source>the stimulator's highest frequency</source>
        <translation>a maior frequência do estimulador</translation>
    </message>
    <message>
        <source>the safety envelope's largest frequency</source>
        <translation>a maior frequência do envelope de segurança</translation>
    </message>
</context>
<context>
    <name>rehab::widgets::StripChart</name>
    <message>
        <source>No telemetry yet</source>
        <translation>Ainda sem telemetria</translation>
    </message>
</context>
<context>
    <name>rehab::widgets::TimingView</name>
    <message>
        <source>Computation delay</source>
        <translation>Atraso de computação</translation>
    </message>
    <message>
        <source>Delay points</source>
        <translation>Pontos de atraso</translation>
    </message>
    <message>
        <source>Constant delays of the sweep, evenly spaced from 0 to the longest delay.</source>
        <translation>Atrasos constantes da varredura, igualmente espaçados de 0 ao maior atraso.</translation>
    </message>
    <message>
        <source>Longest delay</source>
        <translation>Maior atraso</translation>
    </message>
    <message>
        <source>The longest constant delay of the sweep, in sampling periods.</source>
        <translation>O maior atraso constante da varredura, em períodos de amostragem.</translation>
    </message>
    <message>
        <source>Jitter</source>
        <translation>Jitter</translation>
    </message>
    <message>
        <source>Also run the loop with a delay drawn at random each sample between the two bounds (an interrupt routine whose branches take different times).</source>
        <translation>Simular também a malha com um atraso sorteado a cada amostra entre os dois limites (uma rotina de interrupção cujos desvios levam tempos diferentes).</translation>
    </message>
    <message>
        <source>Jitter from</source>
        <translation>Jitter de</translation>
    </message>
    <message>
        <source>The shortest delay of the jitter, in sampling periods.</source>
        <translation>O menor atraso do jitter, em períodos de amostragem.</translation>
    </message>
    <message>
        <source>Jitter to</source>
        <translation>Jitter até</translation>
    </message>
    <message>
        <source>The longest delay of the jitter, in sampling periods; both bounds within one period band (0 to 1, 1 to 2, …).</source>
        <translation>O maior atraso do jitter, em períodos de amostragem; os dois limites dentro de uma mesma faixa de um período (0 a 1, 1 a 2, …).</translation>
    </message>
    <message>
        <source>Runs</source>
        <translation>Simulações</translation>
    </message>
    <message>
        <source>Monte Carlo runs with jitter.</source>
        <translation>Simulações de Monte Carlo com jitter.</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>Semente</translation>
    </message>
    <message>
        <source>The random seed: the same seed gives the same runs.</source>
        <translation>A semente aleatória: a mesma semente dá as mesmas simulações.</translation>
    </message>
    <message>
        <source>Points:</source>
        <translation>Pontos:</translation>
    </message>
    <message>
        <source>Longest (periods):</source>
        <translation>Maior (períodos):</translation>
    </message>
    <message>
        <source>Jitter from (periods):</source>
        <translation>Jitter de (períodos):</translation>
    </message>
    <message>
        <source>to:</source>
        <translation>até:</translation>
    </message>
    <message>
        <source>Runs:</source>
        <translation>Simulações:</translation>
    </message>
    <message>
        <source>Seed:</source>
        <translation>Semente:</translation>
    </message>
    <message>
        <source>Not computed: %1 Correct the red fields.</source>
        <translation>Não calculado: %1 Corrija os campos em vermelho.</translation>
    </message>
    <message>
        <source>Computing the timing study…</source>
        <translation>Calculando o estudo de temporização…</translation>
    </message>
    <message>
        <source>%1 delays and %2 jitter runs simulated in %3 ms.</source>
        <translation>%1 atrasos e %2 simulações com jitter em %3 ms.</translation>
    </message>
    <message>
        <source>Timing: the specification holds up to a delay of %1 µs.</source>
        <translation>Temporização: a especificação se mantém até um atraso de %1 µs.</translation>
    </message>
</context>
<context>
    <name>rehab::widgets::WheelchairTab</name>
    <message>
        <source>Speed loops</source>
        <translation>Malhas de velocidade</translation>
    </message>
    <message>
        <source>Motion</source>
        <translation>Movimento</translation>
    </message>
    <message>
        <source>Sip-and-puff</source>
        <translation>Sopro e sucção</translation>
    </message>
    <message>
        <source>Device</source>
        <translation>Dispositivo</translation>
    </message>
</context>
<context>
    <name>std</name>
    <message>
        <source>The %1 range must be positive with its upper end at or above its lower end (got %L2 .. %L3).</source>
        <translation>A faixa de %1 deve ser positiva, com o limite superior maior ou igual ao inferior (recebido %L2 .. %L3).</translation>
    </message>
</context>
<context>
    <name>wheelchair</name>
    <message>
        <source>Name the columns in the first line: t [s] and v [m/s], w [rad/s] or the wheel speeds wl, wr [rad/s], e.g. "t,v,w" or "t,wl,wr".</source>
        <translation>Dê nome às colunas na primeira linha: t [s] e v [m/s], w [rad/s] ou as velocidades das rodas wl, wr [rad/s], por exemplo "t,v,w" ou "t,wl,wr".</translation>
    </message>
    <message>
        <source>The recording has no header row. %1</source>
        <translation>A gravação não tem linha de cabeçalho. %1</translation>
    </message>
    <message>
        <source>The header names %1 columns but the data rows have %2; give every column a name.</source>
        <translation>O cabeçalho nomeia %1 colunas, mas as linhas de dados têm %2; dê nome a todas as colunas.</translation>
    </message>
    <message>
        <source>The recording has two columns for "%1" (columns %2 and %3); keep one.</source>
        <translation>A gravação tem duas colunas para "%1" (colunas %2 e %3); mantenha uma.</translation>
    </message>
    <message>
        <source>The recording has no time column. %1</source>
        <translation>A gravação não tem coluna de tempo. %1</translation>
    </message>
    <message>
        <source>The recording gives only one wheel speed (%1); give both wl and wr, or v and w.</source>
        <translation>A gravação traz a velocidade de uma roda só (%1); dê wl e wr, ou v e w.</translation>
    </message>
    <message>
        <source>The recording has a time column but no speed. %1</source>
        <translation>A gravação tem coluna de tempo, mas nenhuma velocidade. %1</translation>
    </message>
    <message>
        <source>The recording has %1 samples; at least %2 are needed.</source>
        <translation>A gravação tem %1 amostras; são necessárias pelo menos %2.</translation>
    </message>
    <message>
        <source>The time does not increase at data row %1 (t = %2 s after %3 s): the rows must be in time order, without repeated times.</source>
        <translation>O tempo não aumenta na linha de dados %1 (t = %2 s depois de %3 s): as linhas devem estar em ordem de tempo, sem tempos repetidos.</translation>
    </message>
    <message>
        <source>The CSV needs three columns: time [s], input voltage [V], wheel speed.</source>
        <translation>O CSV precisa de três colunas: tempo [s], tensão de entrada [V], velocidade da roda.</translation>
    </message>
</context>
</TS>
